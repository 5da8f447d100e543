// The generalised wall boundary of Adami, Hu & Adams (2012, J. Comput. Phys. 231:7057), docs/solver.md
// section 8: before every rate evaluation each boundary particle w takes the pressure the liquid around it
// extrapolates to its position,
//   P_w = (sum_f P_f W_wf + b . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf        (their eq. 27)
// with b = (-a_g(t), [0,] -g) the body force of the tank frame (the walls are at rest in it), and the density
// of that pressure by the inverted Tait equation. The wall then pushes back with the pressure the liquid has
// at the wall, so the wall surface lies half way between the last liquid and first boundary layer (where the
// particles put it) instead of a layer inside; with no viscosity on the wall pairs the liquid slips.
// With wall_impedance beta > 0 the wall adds beta rho0 c0 max(u_n, 0), u_n = n . sum_f g_wf v_f W_wf /
// sum_f W_wf with g_wf = max(1 - r_wf^2/dx^2, 0) and n the wall's outward normal: the scale is the pressure
// of a fluid stopped by a rigid wall in the acoustic limit (Joukowsky's water-hammer pressure rho c u; the
// rigid-wall Riemann problem of Zhang, Hu & Adams 2017, J. Comput. Phys. 335:605), counted only for liquid
// closer to the wall particle than dx, i.e. past its place in front of the wall (a liquid particle there is
// dx from the first wall layer), so that flow along the wall is not damped. Where the liquid's pressure is
// small, at the contact line, the extrapolated pressure alone does not stop liquid that the frame's
// acceleration presses against the wall. Nor can the wall pull: its pairs' pressure term is floored at 0
// (Params::pp_min), so that liquid in tension beside it is not drawn through it.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "sph.hpp"

namespace slosh::solver::detail {

namespace {

/// The outward unit normal (from the liquid into the wall) of the walls a boundary particle at x lies
/// behind: box faces, the cylinder's radius, bottom and roof; at an edge or corner the normalised sum of its
/// faces' normals.
template <int D>
Vec<D> wall_normal(const TankModel& m, const Vec<D>& x) {
  Vec<D> n{};
  const double z = x[D - 1];
  n[D - 1] = z < 0.0 ? -1.0 : (z > m.height ? 1.0 : 0.0);
  if (m.box || D == 2) {
    n[0] = x[0] > m.half_x ? 1.0 : (x[0] < -m.half_x ? -1.0 : 0.0);
    if constexpr (D == 3) n[1] = x[1] > m.half_y ? 1.0 : (x[1] < -m.half_y ? -1.0 : 0.0);
  } else if constexpr (D == 3) {
    const double r = std::hypot(x[0], x[1]);
    if (r > m.radius) n[0] = x[0] / r, n[1] = x[1] / r;
  }
  double nn = 0.0;
  for (int d = 0; d < D; ++d) nn += n[d] * n[d];
  if (nn > 0.0)
    for (int d = 0; d < D; ++d) n[d] /= std::sqrt(nn);
  return n;
}

/// The equation of state at rho0, shared by every wall particle at P <= 0.
struct RestState {
  double p_rho2 = 0.0;
  std::array<float, kRecB> rec{};
};

/// The wall state of the boundary particles of cells [lo, hi) under the body force `body`, with the pair
/// loop's arithmetic T and candidate compaction (its float mirrors are current after equation_of_state()).
template <int D, KernelKind K, class T>
SLOSH_CLONES void wall_cells(Sim<D>& sim, const Vec<D>& body, const RestState& rest, std::size_t lo,
                             std::size_t hi) {
  const Params& p = sim.p;
  const Grid<D>& grid = sim.grid;
  Boundary<D>& bd = sim.bd;
  const Source<D, T> fs = source_t<D, T>(sim.f), bs = source_t<D, T>(bd);
  const WallPressureOp<D, K, T> op{sim.ker, fs, T(1.0 / (p.dx * p.dx))};
  const T rc2 = T(p.rc2);
  constexpr int kRows = Grid<D>::kRows;
  Rows<D> rows{}, rg{};
  for (std::size_t c = lo; c < hi; ++c) {
    const std::size_t b0 = grid.bstart[c], b1 = grid.bstart[c + 1];
    if (b0 == b1) continue;
    // The liquid's rows around the cell, once for all its particles; most wall particles above the liquid
    // have none, and their sums stay 0.
    grid.rows(grid.unlinear(c), rows);
    grid.ranges(rows, grid.fstart, rg);
    bool liquid = false;
    for (int r = 0; r < kRows; ++r) liquid = liquid || rg[2 * r] < rg[2 * r + 1];
    for (std::size_t a = b0; a < b1; ++a) {
      std::array<T, D> xa;
      for (int d = 0; d < D; ++d) xa[d] = bs.x[d][a];
      typename WallPressureOp<D, K, T>::Acc s{};
      if (liquid) for_ranges<D, true, kRows>(fs.x, rg, kRows, xa, rc2, op, s, p.compaction);
      const double w = lane_sum(s.w);
      double P = 0.0;
      if (w > 0.0) {
        P = lane_sum(s.pw);
        for (int d = 0; d < D; ++d) P += body[d] * lane_sum(s.rw[d]);
        P /= w;
        if (p.wall_z > 0.0) {
          double un = 0.0;
          for (int d = 0; d < D; ++d) un += bd.normal[d][a] * lane_sum(s.vw[d]);
          P += p.wall_z * std::max(un / w, 0.0);
        }
      }
      // No suction from a wall (as the dynamic boundary's rho >= rho0): a wall particle at the free surface
      // would otherwise hold the liquid back as it falls away. At P <= 0 (dry particles among them) the
      // state is rest's, the bits the inverted Tait equation gives there (pow(1, y) = 1), computed once.
      if (!(P <= 0.0)) {
        const double rho = p.rho0 * std::pow(1.0 + P / p.B, 1.0 / p.gamma);
        bd.rho[a] = rho;
        sim.eos(rho, bd.p_rho2[a], bd.rec.data() + a * kRecB);
      } else {
        bd.rho[a] = p.rho0, bd.p_rho2[a] = rest.p_rho2;
        std::copy(rest.rec.begin(), rest.rec.end(), bd.rec.begin() + a * kRecB);
      }
      double psi = 1.0;
      if (!bd.wref.empty() && bd.wref[a] > 0.0)
        psi = std::clamp((w / bd.wref[a] - bd.occ_lo) / bd.occ_span, 0.0, 1.0);
      bd.rec[a * kRecB + kRecPsi] = static_cast<float>(psi);
    }
  }
}

/// The share of a full lattice's kernel sum that a particle level with the top layer sees: its own layer
/// and those below, L_0 + sum_{l>0} L_l of L_0 + 2 sum_{l>0} L_l, with L_l the sum of W over the layer l
/// spacings dz away (horizontal spacing dx).
template <int D>
double level_share(const Kernel<D>& ker, double dx, double dz) {
  const double rc = ker.support();
  const int n = static_cast<int>(std::ceil(rc / std::min(dx, dz)));
  double own = 0.0, side = 0.0;
  for (int l = 0; l <= n; ++l) {
    double layer = 0.0;
    for (int i = -n; i <= n; ++i)
      for (int j = (D == 3 ? -n : 0); j <= (D == 3 ? n : 0); ++j) {
        const double r = std::sqrt(dx * dx * double(i * i + j * j) + dz * dz * double(l * l));
        if (r < rc) layer += ker.w(r);
      }
    (l == 0 ? own : side) += layer;
  }
  return (own + side) / (own + 2.0 * side);
}

}  // namespace

template <int D>
template <KernelKind K>
void Sim<D>::adami_k(double ag) {
  const Vec<D> body = p.body_force<D>(ag);
  const bool single = cfg.precision == "single";
  RestState rest;
  eos(p.rho0, rest.p_rho2, rest.rec.data());
  parallel_for(grid.ncells, kCellGrain, [&](std::size_t lo, std::size_t hi) {
    single ? wall_cells<D, K, float>(*this, body, rest, lo, hi)
           : wall_cells<D, K, double>(*this, body, rest, lo, hi);
  });
}

template <int D>
void Sim<D>::wall_normals() {
  for (int d = 0; d < D; ++d) bd.normal[d].assign(bd.n, 0.0);
  for (std::size_t a = 0; a < bd.n; ++a) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = bd.x[d][a];
    const Vec<D> n = wall_normal<D>(model, x);
    for (int d = 0; d < D; ++d) bd.normal[d][a] = n[d];
  }
}

template <int D>
void Sim<D>::wall_state(double ag) {
  if (!p.adami) return;
  if (p.kernel == KernelKind::CubicSpline)
    adami_k<KernelKind::CubicSpline>(ag);
  else
    adami_k<KernelKind::WendlandC2>(ag);
}

/// The occupancy of a side-wall particle (wall_occupancy "liquid"). A wall particle stands for the mirror
/// image of the liquid in front of it (Adami et al. 2012); where it stands above the liquid's surface that
/// image is empty, yet its pairs still carry the liquid's own term P_a/rho_a^2 and push the liquid at the
/// contact line down: in a 3D box at rest (dx 0.1 m, h = 1.59 dx) the side walls then hold 1.2 % of the
/// liquid's weight down. The occupancy compares the liquid in the particle's support, r = sum_f W_wf / wref,
/// with a full tank's (wref: the liquid lattice continued up to the roof) and ramps psi linearly from 0 at a
/// wall particle one layer above the top liquid layer to 1 at one level with it, on the lattice (r = 1 -
/// r_level and r_level, from the kernel's layer sums below). Bottom and roof particles, and side-wall
/// particles out of the lattice's reach (wref = 0), keep psi = 1: the roof's pairs under an impact are the
/// quantity the 95 % fill measures, and were not re-measured with it.
template <int D>
void Sim<D>::wall_reference() {
  // The plan columns are the lowest liquid layer's particles (every layer repeats its pattern), found
  // through the liquid's cell list (sorted: cells of side >= (2h + skin) / kReach), so that each wall
  // particle visits the columns of the cells around it, not all of them.
  const double z0 = model.layer_z(0);
  const int cz = grid.coord(z0, D - 1);
  std::vector<double> levels;
  for (int k = 0; k < model.nz_tank; ++k) levels.push_back(model.layer_z(k));
  const double rc = ker.support(), rc2 = rc * rc;
  constexpr int R = Grid<D>::kReach;
  bd.wref.assign(bd.n + kLanes, 0.0);
  parallel_for(bd.n, 256, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t a = lo; a < hi; ++a) {
      if (bd.type[a] != kWall) continue;  // the bottom lies under the liquid; the roof keeps psi = 1
      std::array<int, D> c{};
      c[D - 1] = cz;
      const int cx = grid.coord(bd.x[0][a], 0), cy = D == 3 ? grid.coord(bd.x[D - 2][a], D - 2) : 0;
      double s = 0.0;
      for (int j = (D == 3 ? std::max(cy - R, 0) : 0);
           j <= (D == 3 ? std::min(cy + R, grid.n[D - 2] - 1) : 0); ++j)
        for (int i = std::max(cx - R, 0); i <= std::min(cx + R, grid.n[0] - 1); ++i) {
          c[0] = i;
          if constexpr (D == 3) c[1] = j;
          const std::size_t k = grid.linear(c);
          for (std::size_t q = grid.fstart[k]; q < grid.fstart[k + 1]; ++q) {
            if (std::abs(f.x[D - 1][q] - z0) >= 1e-6 * p.dx) continue;
            double r2h = 0.0;
            for (int d = 0; d < D - 1; ++d) r2h += (bd.x[d][a] - f.x[d][q]) * (bd.x[d][a] - f.x[d][q]);
            if (r2h >= rc2) continue;
            for (double z : levels) {
              const double dz = bd.x[D - 1][a] - z, r2 = r2h + dz * dz;
              if (r2 < rc2) s += ker.w(std::sqrt(r2));
            }
          }
        }
      bd.wref[a] = s;
    }
  });
  const double level = level_share<D>(ker, p.dx, model.dz);
  bd.occ_lo = 1.0 - level, bd.occ_span = 2.0 * level - 1.0;
}

template void Sim<2>::wall_state(double);
template void Sim<3>::wall_state(double);
template void Sim<2>::wall_reference();
template void Sim<3>::wall_reference();
template void Sim<2>::wall_normals();
template void Sim<3>::wall_normals();

}  // namespace slosh::solver::detail
