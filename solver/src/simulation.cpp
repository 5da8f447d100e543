// run_simulation: the time loop, output schedule, checkpoints and resume (docs/solver.md sections 3 and 4).
#include "slosh/solver/simulation.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>

#include "checkpoint.hpp"
#include "output.hpp"
#include "probes.hpp"
#include "run_files.hpp"
#include "slosh/common/io.hpp"
#include "slosh/common/parallel.hpp"
#include "sph.hpp"

namespace slosh::solver {

using detail::Bookkeeping;
using detail::Sim;

namespace {

std::size_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : 0;
}

/// Refuses, before any particle is placed, a spacing whose liquid alone could not fit in memory: the
/// lattice holds about V / dx^dim liquid particles (counting 1e13 of them would take hours), each of at
/// least 100 bytes (estimate() counts ~200).
void check_liquid_estimate(const SimulationConfig& c) {
  const double liquid = c.dim == 2 ? 2.0 * c.tank.half_extent_x() * c.fill / (c.dx * c.dx)
                                   : c.tank.base_area() * c.fill / (c.dx * c.dx * c.dx);
  const double bytes = 100.0 * liquid, physical = static_cast<double>(physical_memory_bytes());
  if (physical > 0.0 && bytes > c.max_memory_fraction * physical)
    throw InputError(fmt::format(
        "dx: {} m would place about {:.3g} liquid particles, at least {:.3g} GB, more than {:.0f} % of this "
        "machine's {:.1f} GB of memory; use a larger dx",
        c.dx, liquid, bytes / 1e9, 100.0 * c.max_memory_fraction, physical / 1e9));
}

}  // namespace

ParticleCounts count_particles(const SimulationConfig& config) {
  config.validate();
  check_liquid_estimate(config);
  const auto m = detail::tank_model(config);
  ParticleCounts c;
  auto fl = [&](const auto&) { ++c.fluid; };
  auto bn = [&](const auto&, std::uint8_t) { ++c.boundary; };
  if (config.dim == 2)
    detail::place_particles<2>(config, m, fl, bn);
  else
    detail::place_particles<3>(config, m, fl, bn);
  return c;
}

MemoryEstimate estimate(const SimulationConfig& config) {
  MemoryEstimate e;
  e.particles = count_particles(config);
  const std::size_t d = static_cast<std::size_t>(config.dim);
  // Liquid: x, v, x_n, v_n, a (d each) + rho, rho_n, drho, p_rho2 (double) + sort keys (2 uint32) + id +
  // float xs, xf (d each) and the 8-float record; boundary: x (d) + 4 doubles + type + id + float xf (d) and
  // a 4-float record, and with Adami walls their normals (d) and occupancy reference (1 double).
  // (detail::Fluid / detail::Boundary; cells of (2h + skin) / 2.)
  const std::size_t liquid = (5 * d + (config.track_displacement ? d : 0) + 4) * 8 + 3 * 4 + (2 * d + 8) * 4;
  const std::size_t walls = config.boundary == "adami" ? (d + 1) * 8 : 0;
  const std::size_t boundary = (d + 4) * 8 + walls + 1 + 4 + (d + 4) * 4;
  const double h = config.smoothing_length(), side = 1.025 * h;
  const auto m = detail::tank_model(config);
  const double ext = 2.0 * (m.half_x + config.boundary_layers * config.dx) + 4 * side;
  const double cells =
      std::pow(ext / side, config.dim - 1) * ((m.height + 2 * config.boundary_layers * config.dx) / side + 4);
  e.bytes =
      e.particles.fluid * liquid + e.particles.boundary * boundary + static_cast<std::size_t>(cells) * 12;
  e.bytes_per_particle =
      static_cast<double>(e.bytes) / static_cast<double>(std::max<std::size_t>(1, e.particles.total()));
  e.physical_bytes = physical_memory_bytes();
  return e;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

template <int D>
RunSummary run(const SimulationConfig& cfg, const ProgressFn& progress, std::atomic<bool>* cancel) {
  const auto wall0 = Clock::now();
  Sim<D> sim(cfg);
  detail::RunFiles files(cfg, sim.model);
  Bookkeeping bk;
  const std::string fp = detail::physics_fingerprint(cfg);
  if (cfg.resume) {
    detail::load_checkpoint<D>(files.checkpoint, sim, bk, fp);
    files.reopen(bk);
  } else {
    // Only a still surface has a rest state to relax to (an initial tilt is released from the lattice).
    if (cfg.packing == "relaxed" && cfg.initial_tilt == 0.0 && !detail::relaxed_start(sim, cancel)) {
      // Interrupted before t = 0: the folder's files (an earlier run's, if any) stay as they were.
      RunSummary none;
      none.status = RunStatus::Interrupted, none.while_relaxing = true;
      none.particles = {sim.f.n, sim.bd.n};
      none.wall_s = seconds_since(wall0);
      return none;
    }
    files.start();
  }
  auto ag = [&](double t) { return cfg.excitation.at(t + cfg.start); };
  const std::function<double(double)> ag_at = ag;
  if (!cfg.resume) files.write_due(sim, bk, ag_at, nullptr);
  auto last_ckpt = Clock::now();
  auto checkpoint = [&]() {
    files.flush(bk);
    detail::save_checkpoint<D>(files.checkpoint, sim, bk, fp);
    last_ckpt = Clock::now();
  };
  RunSummary sum;
  sum.resumed = cfg.resume;
  try {
    while (sim.t < cfg.duration) {
      if (cancel && cancel->load()) {
        sum.status = RunStatus::Interrupted;
        break;
      }
      // Only the run's end is landed on: outputs never shorten a step (RunFiles::write_due).
      const double remaining = cfg.duration - sim.t;
      double h = sim.dt;
      bool land = false;
      if (remaining <= h * (1.0 + 1e-9))
        h = remaining, land = true;
      else if (remaining < 2.0 * h)
        h = 0.5 * remaining;
      std::optional<detail::ProbeRow> before;
      if (files.probe_due_by(bk, land ? cfg.duration : sim.t + h)) {
        // Sorted afresh, so that the sample does not depend on when the grid was last sorted: a resumed run
        // starts from a grid the checkpoint does not hold. The step's own sort (begin_step) is stable, so the
        // trajectory is unchanged.
        sim.sort_fluid(false);
        detail::HealthRow unused;
        before = detail::measure<D>(sim, ag(sim.t), unused);
      }
      sim.advance(h, ag(sim.t), ag(sim.t + 0.5 * h));
      if (land) sim.t = cfg.duration;
      sim.dt = sim.cfl_dt();
      files.write_due(sim, bk, ag_at, before ? &*before : nullptr);
      if (progress)
        progress(Progress{sim.t, cfg.duration, sim.step, seconds_since(wall0), h, sim.last.roof_fz,
                          sim.last.wall_fx});
      if (cfg.checkpoint_minutes > 0.0 && seconds_since(last_ckpt) >= 60.0 * cfg.checkpoint_minutes)
        checkpoint();
    }
  } catch (const NumericalError& e) {
    files.flush(bk);
    files.write_run_json(sim, sum, "failed", seconds_since(wall0), e.what());
    throw;
  }
  checkpoint();
  sum.particles = {sim.f.n, sim.bd.n};
  sum.steps = sim.step;
  sum.t_end = sim.t;
  sum.wall_s = seconds_since(wall0);
  files.summarise(sum);
  files.write_run_json(sim, sum, to_string(sum.status), sum.wall_s, "");
  return sum;
}

}  // namespace

RunSummary run_simulation(const SimulationConfig& config, const ProgressFn& progress,
                          std::atomic<bool>* cancel) {
  config.validate();
  const MemoryEstimate est = estimate(config);
  if (est.physical_bytes > 0 &&
      static_cast<double>(est.bytes) > config.max_memory_fraction * static_cast<double>(est.physical_bytes))
    throw InputError(
        fmt::format("dx: {} m needs {} liquid + {} boundary particles, about {:.1f} GB, more than "
                    "{:.0f} % of this machine's {:.1f} GB of memory; use a larger dx",
                    config.dx, est.particles.fluid, est.particles.boundary, est.bytes / 1e9,
                    100.0 * config.max_memory_fraction, est.physical_bytes / 1e9));
  return with_threads(config.threads, [&] {
    return config.dim == 2 ? run<2>(config, progress, cancel) : run<3>(config, progress, cancel);
  });
}

}  // namespace slosh::solver
