// Built-in presets. Each is a list of overrides applied on top of the study file (then a study file's own
// [presets.NAME] table, then --set). The numbers behind `quick` and `quick-paper` were measured on the 2-core
// development machine; the measurements are in the preset texts below and the report's "Presets" section.
#include <algorithm>
#include <variant>

#include "slosh/pipeline/study.hpp"
#include "slosh/solver/config_fields.hpp"

namespace slosh::pipeline {

namespace {

/// `p` on the accurate formulation (docs/solver.md section 8): its settings without the formulation terms
/// it chose (alpha, delta), then every setting of the formulation's set (3D) as the preset's own, so that
/// they replace a study file's values as a preset's do (the bundled study gives the paper's kernel, c0,
/// alpha and delta; left to the formulation they would stand, since it fills in only what no layer gave).
Preset on_accurate(const Preset& p, std::string name, std::string summary) {
  Preset a{std::move(name), std::move(summary), {{"solver.formulation", "\"accurate\""}}};
  for (const auto& kv : p.settings)
    if (kv.first != "solver.alpha" && kv.first != "solver.delta") a.settings.push_back(kv);
  for (const auto& f : solver::formulation_settings("accurate", 3)) {
    const bool text = std::holds_alternative<std::string solver::SimulationConfig::*>(
        solver::find_config_field(f.field)->member);
    a.settings.push_back({"solver." + std::string(f.field), text ? "\"" + f.value + "\"" : f.value});
  }
  return a;
}

}  // namespace

std::vector<Preset> builtin_presets() {
  std::vector<Preset> v = {
      {"quick-paper",
       "the former quick preset, on the paper's terms: coarse 3D SPH (dx = 0.2 m, L/dx = 15) over a 10 s "
       "strong-motion window with delta-SPH 0.1 and alpha = 0.01 instead of the paper's alpha = 0.1 "
       "(declared deviation, docs/solver.md 1: at this dx the paper's settings let the 95 % cylinder jam "
       "against the roof, roof force 6.6 MN, and leak through the bottom at t = 8.5-8.9 s under all three "
       "motions tried); its free decay: period -13 %, damping 7.7 % of critical (water: 0.5 %)",
       {{"solver.dim", "3"},
        {"solver.dx", "0.2"},
        {"solver.window", "10.0"},
        {"solver.alpha", "0.01"},
        {"solver.delta", "0.1"},
        // The damping check's tilt must be whole lattice layers: 2 dx (the 0.05 m default is below dx/2 and
        // placed no tilt at all).
        {"periods.free_decay_amplitude", "0.4"},
        {"solver.window_start", "\"auto\""},
        {"solver.output_dt", "0.02"},
        {"solver.vtk_dt", "0.0"},
        {"solver.checkpoint_minutes", "2.0"},
        {"solver.concurrent_cases", "1"}}},
      {"paper",
       "the paper's settings: dx = 0.05 m, alpha = 0.1, no density diffusion, the whole record (hours per "
       "case)",
       {{"solver.dim", "3"},
        {"solver.dx", "0.05"},
        {"solver.window", "0.0"},
        {"solver.alpha", "0.1"},
        {"solver.delta", "0.0"},
        {"solver.output_dt", "0.01"},
        {"solver.vtk_dt", "0.1"},
        {"solver.checkpoint_minutes", "10.0"},
        {"solver.concurrent_cases", "1"}}},
      {"smoke",
       "a few minutes for CI: very coarse 3D SPH (dx = 0.3 m, the coarsest the solver accepts) over 0.3 s of "
       "motion, every case, table and figure; its numbers mean nothing physically",
       {{"solver.dim", "3"},
        {"solver.dx", "0.3"},
        {"solver.window", "0.3"},
        {"solver.window_start", "\"auto\""},
        {"solver.output_dt", "0.02"},
        {"solver.pressure_times", "[0.1, 0.2, 0.3]"},
        {"solver.vtk_dt", "0.0"},
        {"solver.checkpoint_minutes", "1.0"},
        {"solver.concurrent_cases", "1"},
        {"processing.spectrum_periods", "\"0.05:5:40\""},
        {"periods.sph_free_decay", "false"},
        {"periods.damping_check", "false"}}},
  };
  const auto named = [&](const char* n) {
    return *std::find_if(v.begin(), v.end(), [&](auto& p) { return p.name == n; });
  };
  // The default: the accurate formulation (docs/solver.md section 8) at L/dx = 20, within the 45 min budget.
  Preset quick = on_accurate(
      named("quick-paper"), "quick",
      "all 16 cases on a 2-core machine in at most 45 minutes: 3D SPH on the accurate formulation "
      "(docs/solver.md section 8: Adami walls with free slip, Fourtakas delta-SPH, Wendland C2, c0 = 15 "
      "sqrt(gD), in 3D alpha = 0.0025 on a relaxed initial packing, one relaxation per tank and fill) at "
      "dx = 0.15 m (L/dx = 20) with the one-evaluation Verlet step, over a 10 s strong-motion window: 39 min "
      "on 2 cores (AMD EPYC with AVX-512); its damping check (a resonant pulse from rest): period -0.7 %, "
      "damping 1.8 % of critical, where the paper's terms at dx = 0.2 m (quick-paper) give -13 % and 7.7 % "
      "from a released tilt");
  for (auto& [key, value] : quick.settings) {
    if (key == "solver.dx") value = "0.15";
    // 2 dx, whole lattice layers, for a tilt (with solver.packing = "lattice"; the relaxed set pulses).
    if (key == "periods.free_decay_amplitude") value = "0.3";
  }
  quick.settings.push_back({"solver.integrator", "\"verlet\""});
  v.insert(v.begin(), std::move(quick));
  v.push_back(
      on_accurate(named("paper"), "paper-accurate",
                  "the paper's resolution (dx = 0.05 m) and whole records on the accurate formulation "
                  "(docs/solver.md section 8) instead of the paper's terms"));
  return v;
}

}  // namespace slosh::pipeline
