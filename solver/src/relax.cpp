// The relaxed initial packing (docs/solver.md section 8): before t = 0 the liquid lattice moves, in a damped
// pseudo-time, to where the solver's own forces vanish under the hydrostatic load, each particle carrying the
// hydrostatic density of its height. On the lattice the free surface and the contact lines are not in
// balance (their truncated kernels: up to 0.17 g at dx 0.1 m); released from it, a still tank moves at
// 0.015-0.04 sqrt(gD) and, with the accurate formulation's small dissipation, keeps moving for tens of
// seconds. The continuity density is the summation density plus a constant per particle, so the state that
// balances the forces at t = 0 stays balanced where a stable packing exists: at the set's h = 1.59 dx with
// its wall occupancy (walls.cpp; with wall_occupancy "full" the contact line is pushed down and the
// relaxation stalls in re-arrangements there), and at 1.39-1.46 dx and 1.65 dx, where the simple and the
// face-centred cubic lattice are stable (test_packing.cpp).
//
// The descent is FIRE (Bitzek, Bulatov, Gumbsch et al. 2006, Phys. Rev. Lett. 97:170201): the damped
// dynamics' velocity is turned toward the force, and zeroed whenever it runs against it. At h = 1.59 dx the
// packing is not a lattice but a glass with many balanced states; a plain damped dynamics (velocity x
// exp(-1/20) per iteration) coasts from one into the next and, in the study's 3 x 3 m box at dx 0.2 m, was
// still re-arranging at 60 000 iterations, where FIRE stops in the first it reaches (docs/solver.md
// section 8 gives the iteration counts).
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "sph.hpp"

namespace slosh::solver::detail {

namespace {

/// Pseudo-time step in h / sqrt(g D): the forces here are gravity and the pressure of the still liquid (no
/// acoustic stiffness: the density is a function of height), so the step is not the acoustic CFL's. FIRE's
/// largest step: one 4 times longer kept the study's box re-arranging to the cap.
constexpr double kStep = 0.3;
/// No particle moves more than this fraction of dx in one iteration (the first, from the lattice's
/// imbalance at the surface, would otherwise move the top layer by several dx).
constexpr double kMaxMove = 0.05;

/// FIRE's state, with the parameters of Bitzek et al. (2006, their N_min, f_inc, f_dec, alpha_start,
/// f_alpha).
struct Fire {
  static constexpr int kDelay = 5;
  static constexpr double kGrow = 1.1, kShrink = 0.5, kMix0 = 0.1, kMixDecay = 0.99;
  double dt, dt_max, mix = kMix0;
  int downhill = 0;  ///< iterations since the last uphill one
};

/// One FIRE iteration on the pseudo-velocities u (Fluid::v_n) from the accelerations of the last
/// evaluation; returns the largest move, m. Sums in particle order: thread-independent.
template <int D>
double fire_move(Fire& fr, Fluid<D>& f, double max_move) {
  double power = 0.0, uu = 0.0, aa = 0.0;
  for (std::size_t i = 0; i < f.n; ++i)
    for (int d = 0; d < D; ++d) {
      const double a = f.accel(d, i), u = f.v_n[d][i];
      power += a * u, uu += u * u, aa += a * a;
    }
  if (power > 0.0) {
    const double turn = aa > 0.0 ? fr.mix * std::sqrt(uu / aa) : 0.0;
    for (std::size_t i = 0; i < f.n; ++i)
      for (int d = 0; d < D; ++d) f.v_n[d][i] = (1.0 - fr.mix) * f.v_n[d][i] + turn * f.accel(d, i);
    if (++fr.downhill > Fire::kDelay)
      fr.dt = std::min(fr.dt * Fire::kGrow, fr.dt_max), fr.mix *= Fire::kMixDecay;
  } else {
    fr.downhill = 0, fr.dt *= Fire::kShrink, fr.mix = Fire::kMix0;
    for (int d = 0; d < D; ++d) std::fill(f.v_n[d].begin(), f.v_n[d].begin() + f.n, 0.0);
  }
  double umax = 0.0;
  for (std::size_t i = 0; i < f.n; ++i) {
    double u2 = 0.0;
    for (int d = 0; d < D; ++d) {
      double& u = f.v_n[d][i];
      u += fr.dt * f.accel(d, i);
      u2 += u * u;
    }
    umax = std::max(umax, std::sqrt(u2));
  }
  const double scale = fr.dt * umax > max_move ? max_move / (fr.dt * umax) : 1.0;
  for (std::size_t i = 0; i < f.n; ++i)
    for (int d = 0; d < D; ++d) f.x[d][i] += fr.dt * scale * f.v_n[d][i];
  return fr.dt * scale * umax;
}

/// The liquid's positions (with their ids) at the lowest residual seen: what the relaxation returns when it
/// stops at its cap.
template <int D>
struct Snapshot {
  double residual = std::numeric_limits<double>::infinity();
  std::array<std::vector<double>, D> x;
  std::vector<std::uint32_t> id;
  void keep(const Fluid<D>& f, double r) {
    residual = r;
    for (int d = 0; d < D; ++d) x[d].assign(f.x[d].begin(), f.x[d].begin() + f.n);
    id.assign(f.id.begin(), f.id.begin() + f.n);
  }
  void restore(Fluid<D>& f) const {
    for (int d = 0; d < D; ++d) std::copy(x[d].begin(), x[d].end(), f.x[d].begin());
    std::copy(id.begin(), id.end(), f.id.begin());
  }
};

}  // namespace

template <int D>
void Sim<D>::relax(int max_iterations, const std::atomic<bool>* cancel) {
  // Residual bound: a force of 2e-5 g moves a still tank by ~2e-4 m/s in 1 s (measured, box 1 x 0.6 m,
  // D = 0.7 m, dx 0.1 m: the rest state at 1e-3 sqrt(gD) = 2.6e-3 m/s needs below ~1e-3 m/s^2).
  const double tol = kRelaxTolerance * p.g;
  const double depth = model.depth;
  const double step_r = kStep * p.h / std::sqrt(p.g * depth);
  // The pseudo-velocity lives in v_n: the liquid's own velocity stays 0, so that no velocity-dependent term
  // (viscosity, the acoustic wall term) acts on the pseudo-time motion and the balance found is the static
  // one.
  for (int d = 0; d < D; ++d) {
    std::fill(f.v[d].begin(), f.v[d].begin() + f.n, 0.0);
    std::fill(f.v_n[d].begin(), f.v_n[d].begin() + f.n, 0.0);
  }
  relaxation = {};
  Fire fire{step_r, step_r};
  Snapshot<D> best;
  grid.disp = grid.skin;  // sort first
  for (int it = 0;; ++it) {
    // A relaxation at a fine dx runs for minutes to an hour: a study's or simulate's interruption stops it.
    if (cancel && cancel->load(std::memory_order_relaxed)) {
      relaxation.interrupted = true;
      return;
    }
    // As the time loop: re-sort once a particle may have moved more than half the skin (sort_fluid(true)
    // permutes v_n with the positions); the moves below are counted from the sort.
    if (2.0 * grid.disp > grid.skin) sort_fluid(true), grid.disp = grid.disp_n = 0.0;
    for (std::size_t i = 0; i < f.n; ++i) f.rho[i] = hydrostatic_rho(depth - f.x[D - 1][i]);
    equation_of_state();
    const EvalStats s = evaluate(0.0);
    relaxation.iterations = it;
    if (s.max_acc < best.residual) best.keep(f, s.max_acc);
    if (s.max_acc <= tol || it == max_iterations) break;
    grid.disp += fire_move(fire, f, kMaxMove * p.dx);
  }
  best.restore(f);
  relaxation.residual = best.residual;
  relaxation.applied = true;
  relaxation.converged = relaxation.residual <= tol;
  rest_state();
}

template <int D>
void Sim<D>::rest_state() {
  // Each particle at the hydrostatic density of its height (the Verlet step's n - 1 state the same).
  for (std::size_t i = 0; i < f.n; ++i) {
    f.rho[i] = f.rho_n[i] = hydrostatic_rho(model.depth - f.x[D - 1][i]);
    for (int d = 0; d < D; ++d) {
      f.v[d][i] = f.v_n[d][i] = 0.0;
      if (cfg.track_displacement) f.xi[d][i] = f.x[d][i];
    }
  }
  sort_fluid(false);
}

template void Sim<2>::relax(int, const std::atomic<bool>*);
template void Sim<3>::relax(int, const std::atomic<bool>*);
template void Sim<2>::rest_state();
template void Sim<3>::rest_state();

}  // namespace slosh::solver::detail
