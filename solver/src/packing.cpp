// The relaxed packing shared between runs (SimulationConfig::packing_state, docs/solver.md section 8): the
// relaxation depends only on the tank, fill, resolution and the pair physics, so the runs of a study that
// differ in their motion alone start from one relaxed state instead of relaxing sixteen times.
#include <atomic>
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
bool relaxed_start(Sim<D>& sim, const std::atomic<bool>* cancel) {
  const auto& path = sim.cfg.packing_state;
  const std::string key = path.empty() ? std::string() : packing_key(sim.cfg);
  if (!path.empty() && load_packing<D>(path, sim, key)) {
    sim.rest_state();
    return true;
  }
  sim.relax(kRelaxMaxIterations, cancel);
  if (sim.relaxation.interrupted) return false;
  if (!path.empty()) save_packing<D>(path, sim, key);
  return true;
}

template bool relaxed_start<2>(Sim<2>&, const std::atomic<bool>*);
template bool relaxed_start<3>(Sim<3>&, const std::atomic<bool>*);

}  // namespace detail

namespace {

template <int D>
PackingSummary prepare(const SimulationConfig& c, const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::Sim<D> sim(c);
  detail::relaxed_start<D>(sim, cancel);
  const detail::Relaxation& rx = sim.relaxation;
  return {.converged = rx.converged,
          .read = rx.read,
          .interrupted = rx.interrupted,
          .iterations = rx.iterations,
          .residual = rx.residual,
          .tolerance = detail::kRelaxTolerance * sim.p.g,
          .wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
}

}  // namespace

PackingSummary prepare_packing(const SimulationConfig& config, const std::atomic<bool>* cancel) {
  config.validate();
  detail::require(config.packing == "relaxed" && config.initial_tilt == 0.0 && !config.packing_state.empty(),
                  "packing_state",
                  "prepare_packing needs packing 'relaxed', no initial tilt and a packing_state file");
  return with_threads(config.threads, [&] {
    return config.dim == 2 ? prepare<2>(config, cancel) : prepare<3>(config, cancel);
  });
}

}  // namespace slosh::solver
