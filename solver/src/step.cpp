// Rate evaluation (the pair loop over cells), the Shepard filter and the two time integrators.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "sph.hpp"

namespace slosh::solver::detail {

namespace {

/// The rate op of particle a of `own` (liquid if Moving, else boundary: at rest), gathering from the liquid
/// `fs` first; also sets xa, its position in the pair type T. pr_a = P/rho^2 in double (the tensile term).
template <int D, KernelKind K, class T, bool General, bool Moving>
[[gnu::always_inline]] inline RateOp<D, K, T, General> op_at(const PairConsts<T>& pc, const Kernel<D>& ker,
                                                             const Source<D, T>& fs, const Source<D, T>& own,
                                                             std::size_t a, double pr_a,
                                                             std::array<T, D>& xa) {
  RateOp<D, K, T, General> op{pc, ker, fs};
  const std::size_t k = a * own.stride;
  for (int d = 0; d < D; ++d) xa[d] = own.x[d][a], op.va[d] = Moving ? own.v[d][k] : T(0);
  op.rhoa = own.rho[k], op.p_rho2_a = own.p_rho2[k], op.csa = T(own.cs[a * own.cs_stride]);
  op.ra = T(tensile_r(pr_a));
  if constexpr (!Moving) op.psi_a = T(own.psi[a * own.cs_stride]);
  return op;
}

/// The liquid's rate records in the pair arithmetic T (Fluid::rate or rate_d).
template <class T, int D>
T* rates_of(Fluid<D>& f) {
  if constexpr (std::is_same_v<T, float>)
    return f.rate.data();
  else
    return f.rate_d.data();
}

/// Pair sums of the liquid and boundary particles of cells [lo, hi): the solver's hot loop (docs/solver.md 1,
/// 5). Liquid pairs follow the half stencil (gather_forward): each pair's share of its later particle is
/// added to that particle's rate record, which the caller zeroed and finish_rates completes. The cells
/// [lo, hi) are one z-slab of kReach layers: the shares land in it and the next one.
template <int D, KernelKind K, class T, bool General>
SLOSH_CLONES EvalStats rate_cells(Sim<D>& sim, double ag, std::size_t lo, std::size_t hi) {
  const Params& p = sim.p;
  const Grid<D>& grid = sim.grid;
  Fluid<D>& f = sim.f;
  Boundary<D>& bd = sim.bd;
  const Source<D, T> fs = source_t<D, T>(f), bs = source_t<D, T>(bd);
  const PairConsts<T> pc(p), pc_wall(p.wall_pairs()), pc_from_wall(p.wall_pairs_from_wall());
  const T rc2 = T(p.rc2);
  const Compaction how = p.compaction;
  const bool adami = p.adami;
  std::array<T, D> hydro{};  // Fourtakas et al. (2019): rho0 b / c0^2 (RateOp::hydro)
  if (p.fourtakas) {
    const double k = p.rho0 / (p.c0 * p.c0);
    const auto b = p.body_force<D>(ag);
    for (int d = 0; d < D; ++d) hydro[d] = T(b[d] * k);
  }
  T* const rates = rates_of<T>(f);
  using Slot = RateSlot<D>;
  EvalStats st;
  Rows<D> rows{};
  for (std::size_t c = lo; c < hi; ++c) {
    const std::size_t a0 = grid.fstart[c], a1 = grid.fstart[c + 1], b0 = grid.bstart[c],
                      b1 = grid.bstart[c + 1];
    if (a0 == a1 && b0 == b1) continue;
    grid.rows(grid.unlinear(c), rows);
    for (std::size_t a = a0; a < a1; ++a) {
      std::array<T, D> xa;
      auto op = op_at<D, K, T, General, true>(pc, sim.ker, fs, fs, a, f.p_rho2[a], xa);
      op.diffuse = T(p.delta_hc0), op.hydro = hydro, op.rate = rates;
      op.vector_scatter = how != Compaction::Portable;
      typename RateOp<D, K, T, General>::Acc s{};
      gather_forward<D>(grid, rows, a, fs.x, xa, rc2, op, s, how);
      const double from_liquid_x = adami ? lane_sum(s.acc[0]) : 0.0;
      op.src = bs, op.p = pc_wall;
      gather<D, false>(grid, rows, grid.bstart, bs.x, xa, rc2, op, s, how);
      // Adami walls: the force on the walls along x is minus the liquid's acceleration from its wall pairs
      // (the same pair term, summed on this side), so the boundary loop below needs only the roof.
      if (adami) st.wall_fx -= p.mass * (lane_sum(s.acc[0]) - from_liquid_x);
      T* r = rates + a * kRate;
      for (int d = 0; d < D; ++d) {
        r[Slot::kAcc + d] += T(lane_sum(s.acc[d]));
        r[Slot::kXs + d] += T(lane_sum(s.xs[d]));
      }
      r[Slot::kDrho] += T(lane_sum(s.cont));
      st.de += p.mass * lane_sum(s.de);
      for (std::size_t j = 0; j < kLanes; ++j) st.max_mu = std::max(st.max_mu, double(s.mu[j]));
    }
    // Boundary particles: the continuity equation from liquid neighbours (boundaries are at rest), and the
    // force of the liquid on them, m_a times the pair terms with the liquid-wall constants: the reaction to
    // the liquid's acceleration from these pairs (momentum-consistent probes, docs/solver.md section 3).
    // Adami walls take their density from the liquid (walls.cpp) and their x force from the liquid's side
    // (above): only the roof's vertical force is summed here.
    for (std::size_t a = b0; a < b1; ++a) {
      if (adami && bd.type[a] != kRoof) continue;
      std::array<T, D> xa;
      // Not const: with a const op GCC 12 left this lane loop scalar in the AVX2 clone (perf: 17 % of the
      // rate loop's samples in scalar float math before, 6 % after).
      auto op = op_at<D, K, T, General, false>(pc_from_wall, sim.ker, fs, bs, a, bd.p_rho2[a], xa);
      typename RateOp<D, K, T, General>::Acc s{};
      gather<D, true>(grid, rows, grid.fstart, fs.x, xa, rc2, op, s, how);
      bd.drho[a] = lane_sum(s.cont);
      for (std::size_t j = 0; j < kLanes; ++j) st.max_mu = std::max(st.max_mu, double(s.mu[j]));
      if (!adami) st.wall_fx += p.mass_b * lane_sum(s.acc[0]);
      if (bd.type[a] == kRoof) st.roof_fz += p.mass_b * lane_sum(s.acc[D - 1]);
    }
  }
  return st;
}

/// The liquid's rates of [lo, hi) from their pair sums: body forces in the tank frame (gravity and f_frame =
/// -a_g along x, docs/solver.md, Excitation), the XSPH factor, the density rate in double; the stats of the
/// time step.
template <int D, class T>
EvalStats finish_rates(Sim<D>& sim, T* rates, double ag, std::size_t lo, std::size_t hi) {
  using Slot = RateSlot<D>;
  Fluid<D>& f = sim.f;
  const double xsph = sim.p.xsph;
  EvalStats st;
  for (std::size_t a = lo; a < hi; ++a) {
    T* r = rates + a * kRate;
    f.drho[a] = static_cast<double>(r[Slot::kDrho]);
    double amag = 0.0, umag = 0.0, check = f.drho[a];
    for (int d = 0; d < D; ++d) {
      double acc = static_cast<double>(r[Slot::kAcc + d]);
      if (d == 0) acc -= ag;
      if (d == D - 1) acc -= sim.p.g;
      r[Slot::kAcc + d] = T(acc);
      const T xs = T(xsph * static_cast<double>(r[Slot::kXs + d]));
      r[Slot::kXs + d] = xs;
      const double u = f.v[d][a] + static_cast<double>(xs);  // the position rate
      amag += acc * acc;
      umag += u * u;
      check += acc;
    }
    st.max_acc = std::max(st.max_acc, std::sqrt(amag));
    st.max_u = std::max(st.max_u, std::sqrt(umag));
    if (!std::isfinite(check)) ++st.nonfinite;
  }
  return st;
}

}  // namespace

template <int D>
template <KernelKind K>
EvalStats Sim<D>::evaluate_k(double ag) {
  // The half stencil adds shares to particles up to kReach layers above a slab of kSlab = kReach layers:
  // slabs of one parity write disjoint particles, so even slabs run in parallel, then odd ones, each in
  // cell order; the order of every sum depends only on the particles, never on the thread count.
  constexpr std::size_t kSlab = Grid<D>::kReach;
  const std::size_t layer = grid.ncells / static_cast<std::size_t>(grid.n[D - 1]);
  const std::size_t nslab = (static_cast<std::size_t>(grid.n[D - 1]) + kSlab - 1) / kSlab;
  const std::size_t nfin = (f.n + 8191) / 8192;
  blocks.assign(nslab + nfin, EvalStats{});
  const bool single = cfg.precision == "single";
  parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
    f.with_rates([&](auto* r) { std::fill(r + lo * kRate, r + hi * kRate, 0); });
  });
  // The float loop without the laminar and diffusion terms where they are off; double keeps one version.
  const bool general = p.nu4 != 0.0 || p.delta_hc0 != 0.0;
  for (std::size_t parity = 0; parity < 2; ++parity) {
    parallel_for((nslab + 1 - parity) / 2, 1, [&](std::size_t i, std::size_t) {
      const std::size_t k = 2 * i + parity, lo = k * kSlab * layer;
      const std::size_t hi = std::min(lo + kSlab * layer, grid.ncells);
      blocks[k] = !single   ? rate_cells<D, K, double, true>(*this, ag, lo, hi)
                  : general ? rate_cells<D, K, float, true>(*this, ag, lo, hi)
                            : rate_cells<D, K, float, false>(*this, ag, lo, hi);
    });
  }
  parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
    blocks[nslab + lo / 8192] = f.with_rates([&](auto* r) { return finish_rates(*this, r, ag, lo, hi); });
  });
  EvalStats all;
  for (const auto& b : blocks) {
    all.max_mu = std::max(all.max_mu, b.max_mu);
    all.max_acc = std::max(all.max_acc, b.max_acc);
    all.max_u = std::max(all.max_u, b.max_u);
    all.de += b.de;
    all.wall_fx += b.wall_fx;
    all.roof_fz += b.roof_fz;
    all.nonfinite += b.nonfinite;
  }
  if (all.nonfinite > 0)
    throw NumericalError(
        fmt::format("t = {:.6f} s: {} liquid particles got non-finite accelerations or "
                    "density rates: the run went unstable",
                    t, all.nonfinite));
  return all;
}

template <int D>
EvalStats Sim<D>::evaluate(double ag) {
  wall_state(ag);
  return p.kernel == KernelKind::CubicSpline ? evaluate_k<KernelKind::CubicSpline>(ag)
                                             : evaluate_k<KernelKind::WendlandC2>(ag);
}

template <int D>
template <KernelKind K>
void Sim<D>::shepard_k() {
  // rho_a <- sum m W / sum (m/rho) W over all neighbours, self included (Shepard filter); liquid only.
  const Source<D> fs = source(f), bs = source(bd);
  auto& out = f.drho;  // scratch: the rates are recomputed before they are used
  parallel_for(grid.ncells, kCellGrain, [&](std::size_t lo, std::size_t hi) {
    Rows<D> rows{};
    for (std::size_t c = lo; c < hi; ++c) {
      const std::size_t a0 = grid.fstart[c], a1 = grid.fstart[c + 1];
      if (a0 == a1) continue;
      grid.rows(grid.unlinear(c), rows);
      for (std::size_t a = a0; a < a1; ++a) {
        ShepardOp<D, K> op{p, ker, fs};
        Vec<D> xa;
        for (int d = 0; d < D; ++d) xa[d] = f.x[d][a];
        typename ShepardOp<D, K>::Acc s{};
        gather<D, true>(grid, rows, grid.fstart, fs.x, xa, p.rc2, op, s);
        op.src = bs, op.p.mass = p.mass_b;
        gather<D, false>(grid, rows, grid.bstart, bs.x, xa, p.rc2, op, s);
        out[a] = lane_sum(s.num) / lane_sum(s.den);
      }
    }
  });
  for (std::size_t a = 0; a < f.n; ++a) f.rho[a] = out[a];
}

template <int D>
void Sim<D>::shepard() {
  if (p.kernel == KernelKind::CubicSpline)
    shepard_k<KernelKind::CubicSpline>();
  else
    shepard_k<KernelKind::WendlandC2>();
}

template <int D>
void Sim<D>::update(double hdt, double max_u, bool rates_at_start) {
  // phi = phi0 + hdt * rate (both predictor-corrector stages and the symplectic half step). The position
  // rate is v + xs with v of the evaluation: the start-of-step v_n (rates_at_start) or the current v.
  using Slot = RateSlot<D>;
  auto body = [&](const auto* rate) {
    parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
      for (int d = 0; d < D; ++d) {
        const double *x_n = f.x_n[d].data(), *v_n = f.v_n[d].data();
        const double* ve = rates_at_start ? v_n : f.v[d].data();
        double *x = f.x[d].data(), *v = f.v[d].data();
        for (std::size_t i = lo; i < hi; ++i) {
          const auto* r = rate + i * kRate;
          x[i] = x_n[i] + hdt * (ve[i] + static_cast<double>(r[Slot::kXs + d]));
          v[i] = v_n[i] + hdt * static_cast<double>(r[Slot::kAcc + d]);
        }
      }
      for (std::size_t i = lo; i < hi; ++i) f.rho[i] = f.rho_n[i] + hdt * f.drho[i];
    });
  };
  f.with_rates(body);
  // Boundary density clamped at rho >= rho0 after each update (SPHysics, DualSPHysics).
  for (std::size_t i = 0; i < bd.n; ++i) bd.rho[i] = std::max(p.rho0, bd.rho_n[i] + hdt * bd.drho[i]);
  grid.disp = grid.disp_n + hdt * max_u;
}

template <int D>
void Sim<D>::begin_step() {
  sort_fluid(false);
  if (p.shepard_every > 0 && step > 0 && step % static_cast<std::uint64_t>(p.shepard_every) == 0) shepard();
}

template <int D>
void Sim<D>::save_start() {
  // The state at n moves to x_n/v_n/rho_n (swap, no copy); the stage updates write x, v, rho from it.
  for (int d = 0; d < D; ++d) f.x[d].swap(f.x_n[d]), f.v[d].swap(f.v_n[d]);
  f.rho.swap(f.rho_n);
  bd.rho.swap(bd.rho_n);
}

template <int D>
void Sim<D>::advance(double h, double ag_n, double ag_half) {
  // Predictor-corrector (Monaghan 1989, SPHysics): rates at n, half step, rates at n+1/2,
  // phi^{n+1} = 2 phi^{n+1/2} - phi^n = phi^n + dt rate^{n+1/2}.
  // Symplectic (Leimkuhler; as DualSPHysics): same half step, then v^{n+1} = v^n + dt a^{n+1/2},
  // x^{n+1} = x^{n+1/2} + dt/2 (v^{n+1} + XSPH^{n+1/2}), rho^{n+1} = rho^n (2 - eps)/(2 + eps).
  if (p.verlet) return advance_verlet(h, ag_n);
  begin_step();
  equation_of_state();
  const EvalStats s1 = evaluate(ag_n);
  save_start();
  update(0.5 * h, s1.max_u, true);
  ensure_grid(true);
  equation_of_state();
  const EvalStats s2 = evaluate(ag_half);
  if (!p.symplectic) {
    update(h, s2.max_u, false);
  } else {
    parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i) {
        for (int d = 0; d < D; ++d) {
          const double xs = f.xsph(d, i);
          const double vn = f.v_n[d][i] + h * f.accel(d, i);
          f.x[d][i] += 0.5 * h * (vn + xs);
          f.v[d][i] = vn;
        }
        const double eps = -f.drho[i] / f.rho[i] * h;
        f.rho[i] = f.rho_n[i] * (2.0 - eps) / (2.0 + eps);
      }
    });
    for (std::size_t i = 0; i < bd.n; ++i) {
      const double eps = -bd.drho[i] / bd.rho[i] * h;
      bd.rho[i] = std::max(p.rho0, bd.rho_n[i] * (2.0 - eps) / (2.0 + eps));
    }
    grid.disp = grid.disp_n + 0.5 * h * s1.max_u + 0.5 * h * (s2.max_u + h * s2.max_acc);
  }
  end_step(s2, h);
}

template <int D>
void Sim<D>::end_step(const EvalStats& s, double h) {
  last = s;
  thermal += h * s.de;
  // The wall forces of the rates that advance the step: their sum times h is exactly the momentum the walls
  // gave the liquid over the step.
  roof_window.add_step(s.roof_fz, h);
  shear_window.add_step(s.wall_fx, h);
  t += h;
  ++step;
  check_health();
}

#define SLOSH_INSTANTIATE(D)                             \
  template EvalStats Sim<D>::evaluate(double);           \
  template void Sim<D>::shepard();                       \
  template void Sim<D>::update(double, double, bool);    \
  template void Sim<D>::begin_step();                    \
  template void Sim<D>::save_start();                    \
  template void Sim<D>::advance(double, double, double); \
  template void Sim<D>::end_step(const EvalStats&, double);
SLOSH_INSTANTIATE(2)
SLOSH_INSTANTIATE(3)
#undef SLOSH_INSTANTIATE

}  // namespace slosh::solver::detail
