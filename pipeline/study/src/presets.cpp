// Built-in presets. Each is a list of overrides applied on top of the study file (then a study file's own
// [presets.NAME] table, then --set). The numbers behind `quick` were measured on the 2-core development
// machine; the measurements are in the preset texts below and the report's "Presets" section.
#include "slosh/pipeline/study.hpp"

namespace slosh::pipeline {

std::vector<Preset> builtin_presets() {
  return {
      {"quick",
       "all 16 cases on a 2-core machine in at most 45 minutes: coarse 3D SPH (dx = 0.2 m, L/dx = 15) over "
       "a 10 s strong-motion window, with delta-SPH 0.1 and alpha = 0.01 instead of the paper's alpha = 0.1 "
       "(declared deviation, docs/solver.md 1: at this dx the paper's settings let the 95 % cylinder jam "
       "against "
       "the roof, roof force 6.6 MN, and leak through the bottom at t = 8.5-8.9 s under all three motions "
       "tried; with delta-SPH the same Kobe case completes, roof force 0.66 MN)",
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
}

}  // namespace slosh::pipeline
