// The generalised wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231:7057), docs/solver.md
// section 8: before every rate evaluation each boundary particle w takes the pressure the liquid around it
// extrapolates to its position,
//   P_w = (sum_f P_f W_wf + b . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf        (their eq. 27)
// with b = (-a_g(t), [0,] -g) the body force of the tank frame (the walls are at rest in it), and the density
// of that pressure by the inverted Tait equation. The wall then pushes back with the pressure the liquid has
// at the wall, so the wall surface lies half way between the last liquid and first boundary layer (where the
// particles put it) instead of a layer inside; with no viscosity on the wall pairs the liquid slips.
#include <algorithm>
#include <cmath>

#include "sph.hpp"

namespace slosh::solver::detail {

template <int D>
template <KernelKind K>
void Sim<D>::adami_k(double ag) {
  const Source<D> fs = source(f);
  Vec<D> body{};
  body[0] = -ag, body[D - 1] = -p.g;
  parallel_for(grid.ncells, kCellGrain, [&](std::size_t lo, std::size_t hi) {
    Rows<D> rows{};
    for (std::size_t c = lo; c < hi; ++c) {
      const std::size_t b0 = grid.bstart[c], b1 = grid.bstart[c + 1];
      if (b0 == b1) continue;
      grid.rows(grid.unlinear(c), rows);
      for (std::size_t a = b0; a < b1; ++a) {
        const WallPressureOp<D, K> op{ker, fs};
        Vec<D> xa;
        for (int d = 0; d < D; ++d) xa[d] = bd.x[d][a];
        typename WallPressureOp<D, K>::Acc s{};
        gather<D, true>(grid, rows, grid.fstart, fs.x, xa, p.rc2, op, s);
        const double w = lane_sum(s.w);
        double P = 0.0;
        if (w > 0.0) {
          P = lane_sum(s.pw);
          for (int d = 0; d < D; ++d) P += body[d] * lane_sum(s.rw[d]);
          P /= w;
        }
        // No suction from a wall (as the dynamic boundary's rho >= rho0): a wall particle at the free surface
        // would otherwise hold the liquid back as it falls away.
        const double rho = p.rho0 * std::pow(1.0 + std::max(P, 0.0) / p.B, 1.0 / p.gamma);
        bd.rho[a] = rho;
        eos(rho, bd.p_rho2[a], bd.rec.data() + a * kRecB);
      }
    }
  });
}

template <int D>
void Sim<D>::wall_state(double ag) {
  if (!p.adami) return;
  if (p.kernel == KernelKind::CubicSpline)
    adami_k<KernelKind::CubicSpline>(ag);
  else
    adami_k<KernelKind::WendlandC2>(ag);
}

template void Sim<2>::wall_state(double);
template void Sim<3>::wall_state(double);

}  // namespace slosh::solver::detail
