#pragma once
// Machine-readable (JSON) and text forms of the analytic results, shared by the CLI and the pipeline.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slosh/analytic/design.hpp"
#include "slosh/analytic/modal.hpp"
#include "slosh/analytic/models.hpp"

namespace slosh::analytic {

/// {"exact": {"impulsive": {mass_ratio, height_ebp_ratio, height_ibp_ratio}, "convective": [{mode, period_s,
/// mass_ratio, height_ebp_ratio, height_ibp_ratio}, ...], "source", "from_memory"}, "housner1963": {...},
/// ...}. A model that does not apply to the shape has "applicable": false, "impulsive": null, "convective":
/// [].
nlohmann::json models_json(const std::vector<MechanicalModel>& models);

/// Side-by-side text table of every model.
std::string models_text(const std::vector<MechanicalModel>& models, const Tank& tank, double depth);

/// One mode: {n, excited, omega_rad_s, period_s, wall_coefficient, mass_ratio, height_ebp_ratio,
/// height_ibp_ratio}.
nlohmann::json mode_json(const SloshingMode& m);

/// Heights, forces, freeboard and roof estimates.
nlohmann::json design_json(const DesignResult& r);
std::string design_text(const DesignResult& r, const Tank& tank);

}  // namespace slosh::analytic
