// The Verlet time step (Verlet 1967; as DualSPHysics, Crespo et al. 2015, Comput. Phys. Commun. 187:204):
// one rate evaluation per step, where the predictor-corrector and the symplectic scheme need two.
#include <algorithm>

#include "sph.hpp"

namespace slosh::solver::detail {

template <int D>
void Sim<D>::advance_verlet(double h, double ag) {
  // x^{n+1} = x^n + dt (v^n + XSPH^n) + dt^2/2 a^n, v^{n+1} = v^{n-1} + 2 dt a^n, rho^{n+1} = rho^{n-1} +
  // 2 dt drho^n; every kVerletSteps-th step (the first included) v^{n+1} = v^n + dt a^n and rho^{n+1} = rho^n
  // + dt drho^n instead, which keeps the two interleaved sequences n even / n odd from drifting apart
  // (DualSPHysics' VerletSteps; kVerletSteps in sph.hpp). v_n and rho_n hold the state at n - 1 (sort_fluid
  // permutes them).
  begin_step();
  equation_of_state();
  const EvalStats s = evaluate(ag);
  const bool corrective = step % kVerletSteps == 0;
  const double span = corrective ? h : 2.0 * h;
  auto body = [&](const auto* rate) {
    using Slot = RateSlot<D>;
    parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
      for (int d = 0; d < D; ++d) {
        double *x = f.x[d].data(), *v = f.v[d].data(), *v_prev = f.v_n[d].data();
        for (std::size_t i = lo; i < hi; ++i) {
          const auto* r = rate + i * kRate;
          const double a = static_cast<double>(r[Slot::kAcc + d]);
          const double from = corrective ? v[i] : v_prev[i];
          x[i] += h * (v[i] + static_cast<double>(r[Slot::kXs + d])) + 0.5 * h * h * a;
          v_prev[i] = v[i];
          v[i] = from + span * a;
        }
      }
      for (std::size_t i = lo; i < hi; ++i) {
        const double from = corrective ? f.rho[i] : f.rho_n[i];
        f.rho_n[i] = f.rho[i];
        f.rho[i] = from + span * f.drho[i];
      }
    });
  };
  f.with_rates(body);
  // The dynamic boundary's densities the same way, clamped at rho >= rho0 (SPHysics, DualSPHysics); Adami
  // walls set theirs from the liquid before every evaluation.
  for (std::size_t i = 0; i < bd.n; ++i) {
    const double from = corrective ? bd.rho[i] : bd.rho_n[i];
    bd.rho_n[i] = bd.rho[i];
    bd.rho[i] = std::max(p.rho0, from + span * bd.drho[i]);
  }
  grid.disp += h * s.max_u + 0.5 * h * h * s.max_acc;
  end_step(s, h);
}

template void Sim<2>::advance_verlet(double, double);
template void Sim<3>::advance_verlet(double, double);

}  // namespace slosh::solver::detail
