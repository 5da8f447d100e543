// The relaxed packing shared between runs (SimulationConfig::packing_state, docs/solver.md section 8): the
// relaxation depends only on the tank, fill, resolution and the pair physics, so the runs of a study that
// differ in their motion alone start from one relaxed state instead of relaxing sixteen times.
#include <chrono>
#include <string>

#include "checkpoint.hpp"
#include "config_table.hpp"
#include "output.hpp"
#include "slosh/common/parallel.hpp"
#include "sph.hpp"

namespace slosh::solver {

std::string packing_key(const SimulationConfig& config) {
  // relax() evaluates the rates at ground acceleration 0 with the liquid at rest: the motion, its window,
  // the probe lines and the output times do not reach it, so they take their defaults here.
  SimulationConfig c = config;
  const SimulationConfig d;
  c.excitation = d.excitation, c.start = d.start, c.duration = d.duration, c.probe_inset = d.probe_inset;
  c.output_dt = d.output_dt, c.vtk_dt = d.vtk_dt, c.pressure_series_dt = d.pressure_series_dt;
  c.pressure_times = d.pressure_times;
  return detail::physics_fingerprint(c);
}

namespace detail {

template <int D>
void relaxed_start(Sim<D>& sim) {
  const auto& path = sim.cfg.packing_state;
  if (path.empty()) return sim.relax();
  const std::string key = packing_key(sim.cfg);
  if (load_packing<D>(path, sim, key)) return sim.rest_state();
  sim.relax();
  save_packing<D>(path, sim, key);
}

template void relaxed_start<2>(Sim<2>&);
template void relaxed_start<3>(Sim<3>&);

}  // namespace detail

namespace {

template <int D>
PackingSummary prepare(const SimulationConfig& c) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::Sim<D> sim(c);
  detail::relaxed_start<D>(sim);
  const detail::Relaxation& rx = sim.relaxation;
  return {.converged = rx.converged,
          .read = rx.read,
          .iterations = rx.iterations,
          .residual = rx.residual,
          .tolerance = detail::kRelaxTolerance * sim.p.g,
          .wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

}  // namespace

PackingSummary prepare_packing(const SimulationConfig& config) {
  config.validate();
  detail::require(config.packing == "relaxed" && config.initial_tilt == 0.0 && !config.packing_state.empty(),
                  "packing_state",
                  "prepare_packing needs packing 'relaxed', no initial tilt and a packing_state file");
  return with_threads(config.threads,
                      [&] { return config.dim == 2 ? prepare<2>(config) : prepare<3>(config); });
}

}  // namespace slosh::solver
