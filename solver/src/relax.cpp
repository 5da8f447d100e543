// The relaxed initial packing (docs/solver.md section 8): before t = 0 the liquid lattice moves, in a damped
// pseudo-time, to where the solver's own forces vanish under the hydrostatic load, each particle carrying the
// hydrostatic density of its height. On the lattice the free surface and the contact lines are not in
// balance (their truncated kernels: up to 0.17 g at dx 0.1 m); released from it, a still tank moves at
// 0.015-0.04 sqrt(gD) and, with the accurate formulation's small dissipation, keeps moving for tens of
// seconds. The continuity density is the summation density plus a constant per particle, so the state that
// balances the forces at t = 0 stays balanced where a stable packing exists: at the set's h = 1.59 dx with
// its wall occupancy in the verify rest tanks (walls.cpp; with wall_occupancy "full" the contact line is
// pushed down and the relaxation stalls in re-arrangements there; in the study's 3 x 3 m box at dx 0.2 m it
// stops at the cap, docs/solver.md section 8), and at 1.39-1.46 dx and 1.65 dx, where the simple and the
// face-centred cubic lattice are stable (test_packing.cpp).
#include <algorithm>
#include <cmath>

#include "sph.hpp"

namespace slosh::solver::detail {

namespace {

/// Pseudo-time step in h / sqrt(g D): the forces here are gravity and the pressure of the still liquid (no
/// acoustic stiffness: the density is a function of height), so the step is not the acoustic CFL's.
constexpr double kStep = 0.3;
/// Velocity damping per iteration, exp(-1/kDampSteps) (measured in the rest box at h = 1.43 dx, dx 0.1 m:
/// 18 reached 1.5e-4 m/s^2 in 1e4 iterations; 8 and 49 were still above 0.03 m/s^2 after 2000-3000).
constexpr double kDampSteps = 20.0;
/// No particle moves more than this fraction of dx in one iteration (the first, from the lattice's
/// imbalance at the surface, would otherwise move the top layer by several dx).
constexpr double kMaxMove = 0.05;

}  // namespace

template <int D>
void Sim<D>::relax() {
  // Residual bound: a force of 2e-5 g moves a still tank by ~2e-4 m/s in 1 s (measured, box 1 x 0.6 m,
  // D = 0.7 m, dx 0.1 m: the rest state at 1e-3 sqrt(gD) = 2.6e-3 m/s needs below ~1e-3 m/s^2).
  const double tol = kRelaxTolerance * p.g;
  const double depth = model.depth;
  const double step_r = kStep * p.h / std::sqrt(p.g * depth), damp = std::exp(-1.0 / kDampSteps);
  // The pseudo-velocity lives in v_n: the liquid's own velocity stays 0, so that no velocity-dependent term
  // (viscosity, the acoustic wall term) acts on the pseudo-time motion and the balance found is the static
  // one.
  for (int d = 0; d < D; ++d) {
    std::fill(f.v[d].begin(), f.v[d].begin() + f.n, 0.0);
    std::fill(f.v_n[d].begin(), f.v_n[d].begin() + f.n, 0.0);
  }
  relaxation = {};
  grid.disp = grid.skin;  // sort first
  for (int it = 0;; ++it) {
    // As the time loop: re-sort once a particle may have moved more than half the skin (sort_fluid(true)
    // permutes v_n with the positions); the moves below are counted from the sort.
    if (2.0 * grid.disp > grid.skin) sort_fluid(true), grid.disp = grid.disp_n = 0.0;
    for (std::size_t i = 0; i < f.n; ++i) f.rho[i] = hydrostatic_rho(depth - f.x[D - 1][i]);
    equation_of_state();
    const EvalStats s = evaluate(0.0);
    relaxation.iterations = it, relaxation.residual = s.max_acc;
    if (s.max_acc <= tol || it == kRelaxMaxIterations) break;
    double vmax = 0.0;
    for (std::size_t i = 0; i < f.n; ++i) {
      double v2 = 0.0;
      for (int d = 0; d < D; ++d) {
        double& u = f.v_n[d][i];
        u = damp * u + step_r * f.accel(d, i);
        v2 += u * u;
      }
      vmax = std::max(vmax, std::sqrt(v2));
    }
    const double lim = kMaxMove * p.dx / step_r;
    const double scale = vmax > lim ? lim / vmax : 1.0;
    for (std::size_t i = 0; i < f.n; ++i)
      for (int d = 0; d < D; ++d) f.x[d][i] += step_r * scale * f.v_n[d][i];
    grid.disp += step_r * scale * vmax;
  }
  relaxation.applied = true;
  relaxation.converged = relaxation.residual <= tol;
  // The state at t = 0: at rest, each particle at the hydrostatic density of its height (the Verlet step's
  // n - 1 state the same), displacements counted from here.
  for (std::size_t i = 0; i < f.n; ++i) {
    f.rho[i] = f.rho_n[i] = hydrostatic_rho(depth - f.x[D - 1][i]);
    for (int d = 0; d < D; ++d) {
      f.v[d][i] = f.v_n[d][i] = 0.0;
      if (cfg.track_displacement) f.xi[d][i] = f.x[d][i];
    }
  }
  sort_fluid(false);
}

template void Sim<2>::relax();
template void Sim<3>::relax();

}  // namespace slosh::solver::detail
