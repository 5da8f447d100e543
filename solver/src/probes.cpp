// Probes (docs/solver.md section 3). Sums are taken per fixed block and combined in block order so that every
// probe is bitwise independent of the thread count.
#include "probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slosh::solver::detail {

namespace {

template <int D>
Vec<D> line_point(double x, double z) {
  Vec<D> p{};
  p[0] = x;
  p[D - 1] = z;
  return p;
}

/// Liquid fraction and Shepard-normalised pressure at a point.
template <int D, KernelKind K>
void interpolate(const Sim<D>& s, const Vec<D>& x, double& vol, double& pressure) {
  InterpOp<D, K> op{s.p, s.ker, source(s.f)};
  typename InterpOp<D, K>::Acc acc{};
  s.for_each_fluid_neighbour_row(
      x, [&](std::size_t b0, std::size_t b1) { for_range<D, true>(op.src.x, b0, b1, x, s.p.rc2, op, acc); });
  vol = lane_sum(acc.vol);
  const double pv = lane_sum(acc.pv);
  pressure = vol > 1e-12 ? pv / vol : 0.0;
}

template <int D>
void interpolate(const Sim<D>& s, const Vec<D>& x, double& vol, double& pressure) {
  if (s.p.kernel == KernelKind::CubicSpline)
    interpolate<D, KernelKind::CubicSpline>(s, x, vol, pressure);
  else
    interpolate<D, KernelKind::WendlandC2>(s, x, vol, pressure);
}

struct ForceBlock {
  double fx = 0, fz_roof = 0, fz_bottom = 0, moment = 0;
};

/// Forces of the liquid on the boundary particles, per block: m_a times the rate loop's pair terms with the
/// liquid-wall constants (RateOp, here in double), so the probe is the reaction to the momentum equation.
template <int D, KernelKind K>
ForceBlock boundary_forces(const Sim<D>& s) {
  const auto& grid = s.grid;
  const auto& bd = s.bd;
  const std::size_t nblk = (grid.ncells + kCellGrain - 1) / kCellGrain;
  std::vector<ForceBlock> blocks(nblk);
  const Source<D> fs = source(s.f);
  const PairConsts<double> pw(s.p.wall_pairs_from_wall());  // as the rate loop's boundary particles
  parallel_for(grid.ncells, kCellGrain, [&](std::size_t lo, std::size_t hi) {
    ForceBlock fb;
    std::array<std::size_t, 2 * Grid<D>::kRows> rows{};
    for (std::size_t c = lo; c < hi; ++c) {
      const std::size_t b0 = grid.bstart[c], b1 = grid.bstart[c + 1];
      if (b0 == b1) continue;
      grid.rows(grid.unlinear(c), rows);
      for (std::size_t a = b0; a < b1; ++a) {
        RateOp<D, K, double, true> op{pw, s.ker, fs};
        Vec<D> xa;
        for (int d = 0; d < D; ++d) xa[d] = bd.x[d][a];
        op.rhoa = bd.rho[a], op.p_rho2_a = bd.p_rho2[a], op.csa = bd.rec[a * kRecB + kRecCs],
        op.ra = tensile_r(bd.p_rho2[a]), op.psi_a = bd.rec[a * kRecB + kRecPsi];
        typename RateOp<D, K, double, true>::Acc acc{};
        for (int r = 0; r < Grid<D>::kRows; ++r)
          for_range<D, true>(fs.x, grid.fstart[rows[2 * r]], grid.fstart[rows[2 * r + 1] + 1], xa, s.p.rc2,
                             op, acc);
        const double fx = s.p.mass_b * lane_sum(acc.acc[0]), fz = s.p.mass_b * lane_sum(acc.acc[D - 1]);
        fb.fx += fx;
        if (bd.type[a] == kRoof) fb.fz_roof += fz;
        if (bd.type[a] == kBottom) fb.fz_bottom += fz;
        // Overturning moment about the y axis through the base centre: M = z Fx - x Fz.
        fb.moment += xa[D - 1] * fx - xa[0] * fz;
      }
    }
    blocks[lo / kCellGrain] = fb;
  });
  ForceBlock all;
  for (const auto& b : blocks) {
    all.fx += b.fx, all.fz_roof += b.fz_roof, all.fz_bottom += b.fz_bottom, all.moment += b.moment;
  }
  return all;
}

template <int D>
bool outside_inner(const Sim<D>& s, std::size_t i) {
  const auto& m = s.model;
  const auto& x = s.f.x;
  if (x[D - 1][i] < 0.0 || x[D - 1][i] > m.height) return true;
  if constexpr (D == 2)
    return std::abs(x[0][i]) > m.half_x;
  else if (m.box)
    return std::abs(x[0][i]) > m.half_x || std::abs(x[1][i]) > m.half_y;
  else
    return std::hypot(x[0][i], x[1][i]) > m.radius;
}

}  // namespace

template <int D>
double free_surface(const Sim<D>& s, double x) {
  const double dz = 0.25 * s.p.dx;
  const int nk = static_cast<int>(std::ceil(s.model.height / dz));
  double above = 0.0;
  for (int k = nk; k >= 0; --k) {
    const double z = k * dz;
    double vol = 0.0, p = 0.0;
    interpolate<D>(s, line_point<D>(x, z), vol, p);
    if (vol >= 0.5) {
      if (k == nk) return z;
      return z + dz * (vol - 0.5) / (vol - above);
    }
    above = vol;
  }
  return 0.0;
}

template <int D>
ProbeRow measure(Sim<D>& s, double ag, HealthRow& health) {
  s.ensure_grid(false);
  s.equation_of_state();
  s.wall_state(ag);
  ProbeRow row;
  row.t = s.t;
  row.ag = ag;
  row.dt = s.dt;
  const auto& m = s.model;
  row.eta_pos = free_surface<D>(s, m.probe_x) - m.depth;
  row.eta_neg = free_surface<D>(s, -m.probe_x) - m.depth;
  row.eta_pos_outer = free_surface<D>(s, m.probe_x_outer) - m.depth;
  row.eta_neg_outer = free_surface<D>(s, -m.probe_x_outer) - m.depth;
  const double tilt = ag / s.p.g;  // a_g / g of this sample (tank-frame tilt, geometry.hpp)
  row.eta_wall_pos = m.wall_extrapolation(row.eta_pos, row.eta_pos_outer, tilt, +1);
  row.eta_wall_neg = m.wall_extrapolation(row.eta_neg, row.eta_neg_outer, tilt, -1);
  const ForceBlock fb = s.p.kernel == KernelKind::CubicSpline ? boundary_forces<D, KernelKind::CubicSpline>(s)
                                                              : boundary_forces<D, KernelKind::WendlandC2>(s);
  row.roof = fb.fz_roof;
  row.shear = fb.fx;
  row.moment = fb.moment;
  // Kinetic energy (relative to the tank) and health, in fixed blocks combined in order.
  const auto& f = s.f;
  constexpr std::size_t grain = 4096;
  struct Blk {
    double ke = 0, mass = 0, vmax = 0, rmin = std::numeric_limits<double>::max(), rmax = 0, disp = 0;
    std::size_t out = 0;
  };
  std::vector<Blk> blk((f.n + grain - 1) / grain);
  parallel_for(f.n, grain, [&](std::size_t lo, std::size_t hi) {
    Blk b;
    for (std::size_t i = lo; i < hi; ++i) {
      double v2 = 0.0, d2 = 0.0;
      for (int d = 0; d < D; ++d) v2 += f.v[d][i] * f.v[d][i];
      if (s.cfg.track_displacement)
        for (int d = 0; d < D; ++d) d2 += (f.x[d][i] - f.xi[d][i]) * (f.x[d][i] - f.xi[d][i]);
      b.ke += 0.5 * s.p.mass * v2;
      const bool out = outside_inner(s, i);
      b.out += out ? 1 : 0;
      b.mass += out ? 0.0 : s.p.mass;
      b.vmax = std::max(b.vmax, std::sqrt(v2));
      b.rmin = std::min(b.rmin, f.rho[i]);
      b.rmax = std::max(b.rmax, f.rho[i]);
      b.disp = std::max(b.disp, std::sqrt(d2));
    }
    blk[lo / grain] = b;
  });
  Blk all;
  for (const auto& b : blk) {
    all.ke += b.ke, all.mass += b.mass, all.out += b.out;
    all.vmax = std::max(all.vmax, b.vmax), all.disp = std::max(all.disp, b.disp);
    all.rmin = std::min(all.rmin, b.rmin), all.rmax = std::max(all.rmax, b.rmax);
  }
  const double total_mass = s.p.mass * static_cast<double>(f.n);
  row.ke = all.ke / total_mass;
  row.mass = all.mass;
  health.outside = all.out;
  health.max_speed = all.vmax;
  health.rho_min = all.rmin;
  health.rho_max = all.rmax;
  health.max_disp = s.cfg.track_displacement ? all.disp : -1.0;
  health.bottom_force = fb.fz_bottom;
  health.thermal = s.thermal;
  return row;
}

template <int D>
Profile wall_pressure(const Sim<D>& s) {
  Profile prof;
  for (int k = 0; k < s.model.pressure_points; ++k) {
    const double z = (k + 0.5) * s.p.dx;
    double vp = 0, pp = 0, vn = 0, pn = 0;
    interpolate<D>(s, line_point<D>(s.model.pressure_x, z), vp, pp);
    interpolate<D>(s, line_point<D>(-s.model.pressure_x, z), vn, pn);
    prof.z.push_back(z);
    prof.p_pos.push_back(pp);
    prof.p_neg.push_back(pn);
    prof.frac_pos.push_back(vp);
    prof.frac_neg.push_back(vn);
  }
  return prof;
}

template ProbeRow measure<2>(Sim<2>&, double, HealthRow&);
template ProbeRow measure<3>(Sim<3>&, double, HealthRow&);
template Profile wall_pressure<2>(const Sim<2>&);
template Profile wall_pressure<3>(const Sim<3>&);
template double free_surface<2>(const Sim<2>&, double);
template double free_surface<3>(const Sim<3>&, double);

}  // namespace slosh::solver::detail
