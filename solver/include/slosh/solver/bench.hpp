#pragma once
// Timing entry point for bench/sph: sets a case up (no files written), takes `steps` time steps and reports
// the work done. Tests never call this; speed is measured by the benchmark program only.
#include <cstdint>

#include "slosh/solver/simulation.hpp"

namespace slosh::solver {

struct BenchReport {
  ParticleCounts particles;
  int steps = 0;
  double wall_s = 0.0;                ///< wall time of the timed steps (setup excluded)
  double simulated_s = 0.0;           ///< simulated time covered by the timed steps
  double pairs_per_evaluation = 0.0;  ///< pairs closer than 2h, counted from both sides, per rate evaluation
  int evaluations_per_step = 2;  ///< rate evaluations per step (SimulationConfig::rate_evaluations_per_step)
  double bytes_per_particle = 0.0;  ///< measured from the allocated arrays
  int threads = 0;
  const char* compaction = "";  ///< the float neighbour list's compaction on this CPU: avx512, avx2, portable
  /// packing "relaxed" (still surface): the relaxation before the steps, which a study's cases of one tank
  /// and fill share (wall time, rate evaluations, whether it met its tolerance).
  bool relaxed = false, relax_converged = false;
  double relax_s = 0.0;
  int relax_iterations = 0;
};

/// Runs `steps` steps of `config` (after its relaxed packing, timed apart, and one untimed warm-up step) in
/// memory.
BenchReport run_benchmark(const SimulationConfig& config, int steps);

}  // namespace slosh::solver
