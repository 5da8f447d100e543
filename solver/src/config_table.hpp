#pragma once
// Internal: what the two files of SimulationConfig's field table share (config_fields.cpp holds the problem
// and output rows, config_fields_physics.cpp the formulation and execution rows).
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/solver/config_fields.hpp"

namespace slosh::solver::detail {

/// Throws InputError "FIELD: WHAT" unless `ok`.
inline void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InputError(fmt::format("{}: {}", field, what));
}

/// Why a field is not a study key: a new key enters every study's hashed settings (docs/study.md), so
/// every SPH task of every existing study would run again; a key is added when a study needs to vary it.
inline constexpr std::string_view kStudyRunsDefault = "not a study key: every study runs the default";

std::vector<ConfigField> formulation_fields();
std::vector<ConfigField> execution_fields();

}  // namespace slosh::solver::detail
