// run_benchmark: times a fixed number of steps in memory (bench/sph). Not used by the solver itself.
#include "slosh/solver/bench.hpp"

#include <chrono>

#include "slosh/common/parallel.hpp"
#include "sph.hpp"

namespace slosh::solver {

namespace {

template <int D>
double count_pairs(const detail::Sim<D>& s) {
  // Pairs closer than 2h, counted from both sides, as one rate evaluation visits them: liquid particles with
  // liquid and boundary neighbours, boundary particles with liquid neighbours (self excluded).
  const auto fs = detail::source(s.f), bs = detail::source(s.bd);
  double total = 0;
  std::array<std::size_t, 2 * detail::Grid<D>::kRows> rows{};
  for (std::size_t c = 0; c < s.grid.ncells; ++c) {
    const std::size_t a0 = s.grid.fstart[c], a1 = s.grid.fstart[c + 1], b0 = s.grid.bstart[c],
                      b1 = s.grid.bstart[c + 1];
    if (a0 == a1 && b0 == b1) continue;
    s.grid.rows(s.grid.unlinear(c), rows);
    auto visit = [&](const detail::Vec<D>& xa, bool with_boundary) {
      const detail::CountOp op;
      detail::CountOp::Acc acc{};
      for (int r = 0; r < detail::Grid<D>::kRows; ++r) {
        detail::for_range<D, true>(fs.x, s.grid.fstart[rows[2 * r]], s.grid.fstart[rows[2 * r + 1] + 1], xa,
                                   s.p.rc2, op, acc);
        if (with_boundary)
          detail::for_range<D, false>(bs.x, s.grid.bstart[rows[2 * r]], s.grid.bstart[rows[2 * r + 1] + 1],
                                      xa, s.p.rc2, op, acc);
      }
      for (std::size_t j = 0; j < detail::kLanes; ++j) total += static_cast<double>(acc.n[j]);
    };
    for (std::size_t a = a0; a < a1; ++a) {
      detail::Vec<D> xa;
      for (int d = 0; d < D; ++d) xa[d] = s.f.x[d][a];
      visit(xa, true);
    }
    for (std::size_t a = b0; a < b1; ++a) {
      detail::Vec<D> xa;
      for (int d = 0; d < D; ++d) xa[d] = s.bd.x[d][a];
      visit(xa, false);
    }
  }
  return total;
}

template <int D>
BenchReport bench(const SimulationConfig& cfg, int steps) {
  detail::Sim<D> sim(cfg);
  BenchReport r;
  r.particles = {sim.f.n, sim.bd.n};
  r.steps = steps;
  r.threads = max_threads();
  r.compaction = detail::to_string(sim.p.compaction);
  if (cfg.packing == "relaxed" && cfg.initial_tilt == 0.0) {
    const auto r0 = std::chrono::steady_clock::now();
    sim.relax();
    r.relax_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    r.relaxed = true, r.relax_converged = sim.relaxation.converged;
    r.relax_iterations = sim.relaxation.iterations;
  }
  auto ag = [&](double t) { return cfg.excitation.at(t + cfg.start); };
  sim.advance(sim.dt, ag(sim.t), ag(sim.t + 0.5 * sim.dt));  // warm-up (first_dt)
  sim.dt = sim.cfl_dt();
  const double t0 = sim.t;
  const auto w0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) {
    sim.advance(sim.dt, ag(sim.t), ag(sim.t + 0.5 * sim.dt));
    sim.dt = sim.cfl_dt();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.simulated_s = sim.t - t0;
  r.pairs_per_evaluation = count_pairs<D>(sim);
  r.evaluations_per_step = cfg.rate_evaluations_per_step();
  r.bytes_per_particle = static_cast<double>(sim.memory_bytes()) / static_cast<double>(r.particles.total());
  return r;
}

}  // namespace

BenchReport run_benchmark(const SimulationConfig& config, int steps) {
  config.validate();
  return with_threads(config.threads,
                      [&] { return config.dim == 2 ? bench<2>(config, steps) : bench<3>(config, steps); });
}

}  // namespace slosh::solver
