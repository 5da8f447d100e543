#pragma once
// The one description of SimulationConfig: a row per field (solver/src/config_fields.cpp) with its run.json
// key, its `slosh simulate` option and help, its range check, whether it can change a run's result, and how
// a study sets it. SimulationConfig::validate(), to_json() and result_json() (run.json, every hash, the
// checkpoint's physics fingerprint), the study's solver.* keys with their defaults
// (pipeline/study/src/settings.cpp) and the simulate options (app/cmd_solver.cpp) are all read from it, so
// adding a solver option is one row here plus its physics (ARCHITECTURE.md, "How to add").
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "slosh/solver/simulation.hpp"

namespace slosh::solver {

/// The per-field check of validate(): a range (numbers; doubles must also be finite) or a list of names
/// (strings). `message` follows "NAME: " in the InputError; a "{}" in it is replaced by the value.
struct FieldCheck {
  enum class Kind { None, Range, Choice };
  Kind kind = Kind::None;
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::vector<std::string_view> choices{};
  std::string_view message{};
};
/// v > 0 (and finite).
FieldCheck positive(std::string_view message);
/// v >= lo.
FieldCheck at_least(double lo, std::string_view message);
/// lo <= v <= hi.
FieldCheck in_range(double lo, double hi, std::string_view message);
/// lo < v <= hi.
FieldCheck above_up_to(double lo, double hi, std::string_view message);
/// Any finite number.
FieldCheck finite(std::string_view message);
FieldCheck one_of(std::vector<std::string_view> names, std::string_view message);

/// What a field can change: a run's result (in result_json(), every hash, and the checkpoint's physics
/// fingerprint), the result but not a resume of it (result_json() only: a resumed run may go on longer or
/// write other snapshots), or nothing the run computes (to_json() alone: run.json records it).
enum class Affects { Result, ResumableResult, Nothing };

/// How a study (pipeline/) sets a field: its own key `solver.NAME`; per case or run from other study keys
/// or its stages; or not at all (every study runs the default).
enum class StudyUse { Key, PerCase, Default };

using ConfigMember =
    std::variant<double SimulationConfig::*, int SimulationConfig::*, bool SimulationConfig::*,
                 std::string SimulationConfig::*, std::vector<double> SimulationConfig::*,
                 std::filesystem::path SimulationConfig::*, Tank SimulationConfig::*,
                 Excitation SimulationConfig::*>;

struct ConfigField {
  std::string_view name;  ///< the member's name ("dx"); the study key is solver.NAME
  ConfigMember member;
  std::string_view json;  ///< run.json "config" key, with units ("dx_m")
  std::string_view help;  ///< `slosh simulate` option help
  FieldCheck check{};     ///< validate()'s check of this field alone
  /// validate()'s checks of this field against others (after `check`; the rows' order is the checks'
  /// order, so the first error reported for an input does not depend on how the checks are written).
  void (*also)(const SimulationConfig&) = nullptr;
  Affects affects = Affects::Result;
  StudyUse study = StudyUse::Key;
  /// Key: the study's default where it differs on purpose from SimulationConfig's (a TOML value), "" = the
  /// same. PerCase and Default: what sets it instead, or why it is not a study key.
  std::string_view study_default{};
  std::string_view study_note{};
  std::string_view cli{};  ///< the option, "" = "--" NAME with dashes for underscores

  /// "--dx", "--output-dt", or `cli`.
  std::string option() const;
};

/// Every field of SimulationConfig, in the order validate() checks them.
const std::vector<ConfigField>& config_fields();
/// nullptr when there is none.
const ConfigField* find_config_field(std::string_view name);

/// Throws InputError "NAME: message" when `c`'s field `f` fails its own check (not `also`).
void check_field(const ConfigField& f, const SimulationConfig& c);

/// One setting of a named formulation: a field of the table and its value as text (as an option takes it).
struct FormulationSetting {
  std::string_view field;
  std::string value;
};
/// The settings of formulation `name` for a run of dimension `dim`, in table order: "paper" none (the
/// defaults are the paper's); "accurate" those of docs/solver.md section 8. Throws InputError for another
/// name.
std::vector<FormulationSetting> formulation_settings(std::string_view name, int dim);
/// Gives `c` the settings of c.formulation, except for the fields where given(field) is true (an option or a
/// study key set them explicitly); returns the settings it applied.
template <class Given>
std::vector<FormulationSetting> apply_formulation(SimulationConfig& c, Given&& given);
/// Sets field `f` of `c` from text (a number, or a name); throws InputError "NAME: ..." if it does not parse.
void set_field_text(const ConfigField& f, SimulationConfig& c, const std::string& text);

template <class Given>
std::vector<FormulationSetting> apply_formulation(SimulationConfig& c, Given&& given) {
  std::vector<FormulationSetting> applied;
  for (auto& s : formulation_settings(c.formulation, c.dim)) {
    if (given(s.field)) continue;
    set_field_text(*find_config_field(s.field), c, s.value);
    applied.push_back(std::move(s));
  }
  return applied;
}

}  // namespace slosh::solver
