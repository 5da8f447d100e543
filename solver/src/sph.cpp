// WCSPH state set-up, sorting, equation of state, Shepard filter and health checks (docs/solver.md 1, 2, 4,
// 5).
#include "sph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slosh::solver::detail {

Params make_params(const SimulationConfig& c, const TankModel& m) {
  Params p;
  const int d = c.dim;
  p.dx = c.dx;
  p.h = c.smoothing_length();
  // m = rho0 x the volume a particle stands for (docs/solver.md sections 1, 2): rho0 dx^d on the one lattice;
  // rho0 dx^(d-1) dz where the depth is not whole layers; the cylinder's liquid rings hold pi R^2 D exactly.
  const bool lattice = m.uniform && m.cell_area == std::pow(c.dx, d - 1);
  p.mass = lattice ? c.rho0 * std::pow(c.dx, d) : c.rho0 * m.particle_volume();
  p.mass_b = m.uniform ? c.rho0 * std::pow(c.dx, d) : c.rho0 * std::pow(c.dx, d - 1) * m.dz;
  p.rho0 = c.rho0;
  p.gamma = c.gamma;
  p.c0 = c.sound_speed();
  p.B = p.c0 * p.c0 * c.rho0 / c.gamma;  // Tait: B = c0^2 rho0 / gamma
  p.g = c.gravity;
  p.rc2 = 4.0 * p.h * p.h;
  p.eta2 = 0.01 * p.h * p.h;
  const bool laminar = c.viscosity == "laminar";
  p.alpha = laminar ? 0.0 : c.alpha;
  p.nu4 = laminar ? 4.0 * c.nu : 0.0;
  p.wall_visc = c.viscosity_wall_factor;
  p.delta_hc0 = c.delta * p.h * p.c0;
  p.fourtakas = c.density_diffusion == "fourtakas";
  p.adami = c.boundary == "adami";
  p.wall_z = c.wall_impedance * c.rho0 * p.c0;
  p.xsph = c.xsph;
  p.kernel = parse_kernel(c.kernel);
  const bool tensile = c.tensile == "on" || (c.tensile == "auto" && p.kernel == KernelKind::CubicSpline);
  p.tensile = tensile ? 1.0 : 0.0;
  p.cfl = c.cfl;
  p.local_c = c.viscosity_sound_speed == "local";
  p.symplectic = c.integrator == "symplectic";
  p.verlet = c.integrator == "verlet";
  p.shepard_every = c.shepard_every;
  p.compaction = best_compaction();
  return p;
}

template <int D>
Sim<D>::Sim(const SimulationConfig& config, bool allocate) : cfg(config) {
  model = tank_model(cfg);
  p = make_params(cfg, model);
  if (D == 2) {
    ker = Kernel<D>(p.kernel, p.h);
  } else {
    ker = Kernel<D>(p.kernel, p.h);
  }
  const double wdp = ker.w(p.h / 1.5);  // Monaghan (2000): dp = h/1.5 (docs/solver.md)
  p.inv_wdp = 1.0 / wdp;
  dt = cfg.first_dt;
  if (!allocate) return;
  place();
  setup_grid();
  sort_boundary();
  sort_fluid(false);
  if (p.adami && p.wall_z > 0.0) wall_normals();
  if (p.adami && cfg.wall_occupancy == "liquid") wall_reference();
}

template <int D>
double Sim<D>::pressure(double rho) const {
  const double r = rho / p.rho0;
  if (p.gamma == 7.0) {
    const double r2 = r * r, r3 = r2 * r;
    return p.B * (r3 * r3 * r - 1.0);
  }
  return p.B * (std::pow(r, p.gamma) - 1.0);
}

template <int D>
double Sim<D>::hydrostatic_rho(double head) const {
  const double P = head > 0.0 ? p.rho0 * p.g * head : 0.0;
  return p.rho0 * std::pow(1.0 + P / p.B, 1.0 / p.gamma);
}

template <int D>
void Sim<D>::place() {
  std::size_t nf = 0, nb = 0;
  place_particles<D>(
      cfg, model, [&](const Vec<D>&) { ++nf; }, [&](const Vec<D>&, std::uint8_t) { ++nb; });
  f.resize(nf, cfg.track_displacement, cfg.precision == "single");
  bd.resize(nb);
  // Hydrostatic density: Tait inverted at P = rho0 g (depth - z) (docs/solver.md section 1); with an initial
  // tilt the depth is the local surface height of the column.
  std::size_t i = 0, k = 0;
  place_particles<D>(
      cfg, model,
      [&](const Vec<D>& x) {
        for (int d = 0; d < D; ++d) f.x[d][i] = x[d];
        const double surface = model.depth + initial_eta(model, cfg.initial_tilt, x[0], D == 3 ? x[1] : 0.0);
        f.rho[i] = hydrostatic_rho(surface - x[D - 1]);
        f.id[i] = static_cast<std::uint32_t>(i);
        if (cfg.track_displacement)
          for (int d = 0; d < D; ++d) f.xi[d][i] = x[d];
        ++i;
      },
      [&](const Vec<D>& x, std::uint8_t type) {
        for (int d = 0; d < D; ++d) bd.x[d][k] = x[d];
        bd.rho[k] = std::max(p.rho0, hydrostatic_rho(model.depth - x[D - 1]));
        bd.type[k] = type;
        bd.id[k] = static_cast<std::uint32_t>(k);
        ++k;
      });
}

template <int D>
void Sim<D>::setup_grid() {
  Vec<D> lo, hi;
  lo.fill(std::numeric_limits<double>::max());
  hi.fill(-std::numeric_limits<double>::max());
  for (std::size_t k = 0; k < bd.n; ++k)
    for (int d = 0; d < D; ++d) lo[d] = std::min(lo[d], bd.x[d][k]), hi[d] = std::max(hi[d], bd.x[d][k]);
  // Cells of (2h + skin) / kReach: the sort stays valid while no particle moved more than skin/2
  // (docs/solver.md 5). Cells of h and of 2h measured the same with the AVX-512 compaction (bench/sph, 3D dx
  // 0.05: 2.0e8 pairs/s per core both); cells of h give the scalar compaction of other CPUs 1.7x fewer
  // candidates.
  const double skin = 0.05 * p.h;
  grid.setup(lo, hi, (2.0 * p.h + skin) / Grid<D>::kReach, skin);
  grid.key.assign(std::max(f.n, bd.n) + kLanes, 0);
  grid.perm.assign(std::max(f.n, bd.n) + kLanes, 0);
}

template <int D>
void Sim<D>::sort_boundary() {
  std::vector<std::uint32_t> key(bd.n), perm(bd.n);
  std::vector<std::uint32_t> cnt(grid.ncells + 1, 0);
  for (std::size_t k = 0; k < bd.n; ++k) {
    std::array<int, D> c{};
    for (int d = 0; d < D; ++d) c[d] = grid.coord(bd.x[d][k], d);
    key[k] = static_cast<std::uint32_t>(grid.linear(c));
    ++cnt[key[k] + 1];
  }
  for (std::size_t c = 0; c < grid.ncells; ++c) cnt[c + 1] += cnt[c];
  grid.bstart = cnt;
  for (std::size_t k = 0; k < bd.n; ++k) perm[cnt[key[k]]++] = static_cast<std::uint32_t>(k);
  Boundary<D> s;
  s.resize(bd.n);
  for (std::size_t k = 0; k < bd.n; ++k) {
    const std::size_t o = perm[k];
    for (int d = 0; d < D; ++d) s.x[d][k] = bd.x[d][o];
    s.rho[k] = bd.rho[o];
    s.type[k] = bd.type[o];
    s.id[k] = bd.id[o];
    // The float mirrors of the pair loop, once: neither the boundary particles nor the grid's centre move.
    for (int d = 0; d < D; ++d) s.xf[d][k] = static_cast<float>(s.x[d][k] - grid.centre[d]);
  }
  bd = std::move(s);
}

template <int D>
template <class Arr>
void Sim<D>::permute(Arr& arr, double pad) {
  using T = typename Arr::value_type;
  if constexpr (std::is_same_v<T, double>) {
    // Scratch: the density rates, dead whenever the liquid is sorted (both integrators recompute them
    // after a sort before using them); saves a per-particle buffer.
    auto& s = f.drho;
    const auto* perm = grid.perm.data();
    parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t k = lo; k < hi; ++k) s[k] = arr[perm[k]];
    });
    for (std::size_t k = f.n; k < s.size(); ++k) s[k] = pad;
    arr.swap(s);
  } else {
    auto& s = grid.key;  // cell keys are no longer needed once perm is built
    for (std::size_t k = 0; k < f.n; ++k) s[k] = arr[grid.perm[k]];
    arr.swap(s);
  }
}

template <int D>
void Sim<D>::sort_fluid(bool mid_step) {
  const std::size_t n = f.n;
  std::size_t bad = n;
  for (std::size_t i = 0; i < n; ++i) {
    std::array<int, D> c{};
    for (int d = 0; d < D; ++d) c[d] = grid.coord(f.x[d][i], d);
    if (!grid.interior(c)) {
      bad = i;
      break;
    }
    grid.key[i] = static_cast<std::uint32_t>(grid.linear(c));
  }
  if (bad < n)
    throw NumericalError(
        fmt::format("t = {:.6f} s: liquid particle {} left the tank (position x = {:.4g} m, "
                    "z = {:.4g} m): the run went unstable",
                    t, f.id[bad], f.x[0][bad], f.x[D - 1][bad]));
  auto& cnt = grid.count;
  std::fill(cnt.begin(), cnt.end(), 0u);
  for (std::size_t i = 0; i < n; ++i) ++cnt[grid.key[i] + 1];
  for (std::size_t c = 0; c < grid.ncells; ++c) cnt[c + 1] += cnt[c];
  std::copy(cnt.begin(), cnt.end(), grid.fstart.begin());
  for (std::size_t i = 0; i < n; ++i) grid.perm[cnt[grid.key[i]]++] = static_cast<std::uint32_t>(i);
  for (int d = 0; d < D; ++d) {
    permute(f.x[d], kFar);
    permute(f.v[d], 0.0);
    if (cfg.track_displacement) permute(f.xi[d], 0.0);
    if (mid_step) permute(f.x_n[d], 0.0);
    if (mid_step || p.verlet) permute(f.v_n[d], 0.0);  // Verlet: v at n - 1
  }
  permute(f.rho, 1.0);
  if (mid_step || p.verlet) permute(f.rho_n, 1.0);
  permute(f.id, 0.0);
  grid.disp_n = mid_step ? grid.disp : 0.0;
  grid.disp = grid.disp_n;
}

template <int D>
void Sim<D>::eos(double rho, double& p_rho2, float* rec) const {
  p_rho2 = pressure(rho) / (rho * rho);
  // Local sound speed c = c0 (rho/rho0)^((gamma-1)/2) = c0 (rho/rho0)^3 for gamma = 7 (SPHysics).
  const double r = rho * (1.0 / p.rho0), c0 = p.c0;
  const double cs =
      p.local_c ? (p.gamma == 7.0 ? c0 * r * r * r : c0 * std::pow(r, 0.5 * (p.gamma - 1.0))) : c0;
  rec[kRecRho] = static_cast<float>(rho), rec[kRecPRho2] = static_cast<float>(p_rho2);
  rec[kRecCs] = static_cast<float>(cs), rec[3] = 0.0f;
}

template <int D>
void Sim<D>::equation_of_state() {
  // The single-precision mirrors of the pair loop are refreshed here, before every rate evaluation.
  parallel_for(f.n, 8192, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      float* rec = f.rec.data() + i * kRecF;
      eos(f.rho[i], f.p_rho2[i], rec);
      for (std::size_t k = kRecV; k < kRecF; ++k) rec[k] = 0.0f;
      for (int d = 0; d < D; ++d)
        rec[kRecV + d] = static_cast<float>(f.v[d][i]),
                    f.xf[d][i] = static_cast<float>(f.x[d][i] - grid.centre[d]);
    }
  });
  // Adami walls: wall_state(), which follows every call, sets the boundary's state and occupancy.
  if (p.adami) return;
  parallel_for(bd.n, 8192, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      eos(bd.rho[i], bd.p_rho2[i], bd.rec.data() + i * kRecB);
      bd.rec[i * kRecB + kRecPsi] = 1.0f;
    }
  });
}

template <int D>
double Sim<D>::cfl_dt() const {
  // dt = CFL min( min_a sqrt(h/|f_a|), h / (c0 + max mu) ) (Monaghan & Kos 1999, as SPHysics).
  const double df = last.max_acc > 0.0 ? std::sqrt(p.h / last.max_acc) : std::numeric_limits<double>::max();
  const double dc = p.h / (p.c0 + last.max_mu);
  return p.cfl * std::min(df, dc);
}

template <int D>
void Sim<D>::check_health() {
  // Non-finite values, particles outside the envelope of the boundary layers, densities out of range.
  const double ext = cfg.boundary_layers * p.dx;
  double rmin = std::numeric_limits<double>::max(), rmax = 0.0;
  std::size_t imin = 0, imax = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = f.rho[i];
    bool finite = std::isfinite(r);
    for (int d = 0; d < D; ++d) finite = finite && std::isfinite(f.x[d][i]) && std::isfinite(f.v[d][i]);
    if (!finite)
      throw NumericalError(
          fmt::format("t = {:.6f} s: liquid particle {}: non-finite position, velocity or "
                      "density (rho = {}): the run went unstable",
                      t, f.id[i], r));
    bool out = f.x[D - 1][i] < -ext || f.x[D - 1][i] > model.height + ext;
    if (model.box || D == 2) {
      out = out || std::abs(f.x[0][i]) > model.half_x + ext;
      if constexpr (D == 3) out = out || std::abs(f.x[1][i]) > model.half_y + ext;
    } else if constexpr (D == 3) {
      out = out || std::hypot(f.x[0][i], f.x[1][i]) > model.radius + ext;
    }
    if (out)
      throw NumericalError(
          fmt::format("t = {:.6f} s: liquid particle {} is outside the tank (x = {:.4g} m, "
                      "z = {:.4g} m): the run went unstable",
                      t, f.id[i], f.x[0][i], f.x[D - 1][i]));
    if (r < rmin) rmin = r, imin = i;
    if (r > rmax) rmax = r, imax = i;
  }
  const bool bad = rmin < 0.9 * p.rho0 || rmax > 1.1 * p.rho0;
  if (!bad) {
    bad_since = -1.0;
    return;
  }
  if (bad_since < 0.0) bad_since = t;
  // "For long": 0.05 s (hundreds of steps) outside [0.9, 1.1] rho0 (docs/solver.md section 4).
  if (t - bad_since > 0.05) {
    const bool low = rmin < 0.9 * p.rho0;
    throw NumericalError(
        fmt::format("t = {:.6f} s: liquid particle {}: density {:.2f} kg/m^3 has been outside "
                    "[0.9, 1.1] rho0 since t = {:.6f} s: the run went unstable",
                    t, f.id[low ? imin : imax], low ? rmin : rmax, bad_since));
  }
}

template class Sim<2>;
template class Sim<3>;

}  // namespace slosh::solver::detail
