// Modal (Veletsos 1984) time history: one Nigam-Jennings SDOF per convective mode (docs/analytic.md §2.1),
// combined into free-surface elevation, pressures, base shear and overturning moment (§2.2, §2.3).
#include <algorithm>
#include <cmath>

#include <gsl/gsl_sf_bessel.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/spectra/sdof.hpp"

namespace slosh::analytic {

void ModalOptions::validate() const {
  if (modes < 1 || modes > 10000)
    throw InputError(fmt::format("modes = {}: must be between 1 and 10000", modes));
  auto check_z = [](double z, const char* what) {
    if (!(z >= 0.0 && z < 1.0)) throw InputError(fmt::format("{} = {}: must be in [0, 1)", what, z));
  };
  check_z(damping, "damping");
  for (double z : mode_damping) check_z(z, "mode damping");
  if (mode_damping.size() > static_cast<std::size_t>(modes))
    throw InputError(fmt::format("{} per-mode dampings given for {} modes", mode_damping.size(), modes));
  if (!(density > 0.0) || !std::isfinite(density))
    throw InputError(fmt::format("density = {}: must be positive", density));
}

namespace {

void check_motion(const TimeSeries& ag) {
  if (ag.values.size() < 2) throw InputError("ground motion has fewer than 2 samples");
  if (!(ag.dt > 0.0) || !std::isfinite(ag.dt))
    throw InputError(fmt::format("ground motion dt = {} s", ag.dt));
  if (!ag.units.empty() && parse_accel_unit(ag.units) != AccelUnit::MPerS2)
    throw InputError(fmt::format("ground motion must be in m/s2 (got '{}')", ag.units));
}

// A_n(t) = w_n^2 D_n(t) of every mode; modes are independent, so the parallel loop writes disjoint
// vectors and the result does not depend on the thread count.
std::vector<std::vector<double>> modal_accelerations(const std::vector<SloshingMode>& modes,
                                                     const TimeSeries& ag, const ModalOptions& opt) {
  std::vector<std::vector<double>> A(modes.size());
  parallel_for(modes.size(), 1, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const double w = modes[i].omega;
      const int idx = static_cast<int>(i);
      // Higher modes beyond the options' count (the 2N check) use the base damping.
      const double z = idx < opt.modes ? opt.damping_of(idx) : opt.damping;
      spectra::sdof_response(ag.values, ag.dt, w, z, &A[i], nullptr);
      for (double& v : A[i]) v *= w * w;
    }
  });
  return A;
}

double peak_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// sum_n coef_n * A_n(t) over the first `count` modes.
std::vector<double> combine(const std::vector<std::vector<double>>& A, const std::vector<double>& coef,
                            std::size_t count, std::size_t n) {
  std::vector<double> out(n, 0.0);
  for (std::size_t k = 0; k < count; ++k)
    for (std::size_t i = 0; i < n; ++i) out[i] += coef[k] * A[k][i];
  return out;
}

void check_point(const Tank& tank, double depth, double x, double y, double z) {
  const double tol = 1e-9 * tank.half_extent_x();
  const bool inside = tank.is_box()
                          ? std::abs(x) <= 0.5 * tank.length + tol && std::abs(y) <= 0.5 * tank.width + tol
                          : std::hypot(x, y) <= tank.radius + tol;
  if (!inside) throw InputError(fmt::format("point ({}, {}) m is outside the tank '{}'", x, y, tank.spec()));
  if (z < -tol || z > depth + tol)
    throw InputError(fmt::format("point height z = {} m is outside the liquid (0 to {} m)", z, depth));
}

}  // namespace

double surface_shape(const Tank& tank, const SloshingMode& mode, double x, double y) {
  if (!mode.excited) return 0.0;
  if (tank.is_box()) {
    // c_n sin(k_n x) with c_n = (-1)^((n-1)/2) 4L/(n^2 pi^2) (docs/analytic.md §2.2).
    const double sign = ((mode.n - 1) / 2) % 2 ? -1.0 : 1.0;
    return sign * 0.5 * tank.length * mode.wall_coefficient * std::sin(mode.k * x);
  }
  // R cos(theta) [2/(lambda^2-1)] J1(lambda r/R)/J1(lambda) = x (R/r) ... (docs/analytic.md §2.3).
  const double r = std::hypot(x, y);
  if (r == 0.0) return 0.0;
  const double lambda = mode.k * tank.radius;
  return tank.radius * (x / r) * mode.wall_coefficient * gsl_sf_bessel_J1(mode.k * r) /
         gsl_sf_bessel_J1(lambda);
}

double impulsive_pressure_shape(const Tank& tank, double depth, double x, double y, double z, int terms) {
  double s = 0.0;
  if (tank.is_box()) {
    // H sum 2(-1)^m/nu^2 sinh(nu x/H)/cosh(nu L/2H) cos(nu z/H), exponentials combined to avoid overflow.
    const double b0 = 0.5 * tank.length / depth;
    for (int m = 0; m < terms; ++m) {
      const double nu = (2 * m + 1) * kPi / 2.0, sg = (m % 2) ? -1.0 : 1.0;
      const double a = nu * x / depth, b = nu * b0;
      const double ratio = (std::exp(a - b) - std::exp(-a - b)) / (1.0 + std::exp(-2.0 * b));
      s += 2.0 * sg / (nu * nu) * ratio * std::cos(nu * z / depth);
    }
    return depth * s;
  }
  // C_i(xi, zeta) H cos(theta), C_i = 2 sum (-1)^n I1(nu xi/gamma)/(I1'(nu/gamma) nu^2) cos(nu zeta).
  const double r = std::hypot(x, y);
  if (r == 0.0) return 0.0;
  const double gamma = depth / tank.radius, xi = r / tank.radius;
  for (int m = 0; m < terms; ++m) {
    const double nu = (2 * m + 1) * kPi / 2.0, sg = (m % 2) ? -1.0 : 1.0;
    const double b = nu / gamma, a = b * xi;
    const double i1p = gsl_sf_bessel_I0_scaled(b) - gsl_sf_bessel_I1_scaled(b) / b;
    const double ratio = gsl_sf_bessel_I1_scaled(a) / i1p * std::exp(a - b);
    s += 2.0 * sg / (nu * nu) * ratio * std::cos(nu * z / depth);
  }
  return s * depth * (x / r);
}

ModalResponse modal_time_history(const Tank& tank, double depth, const TimeSeries& ag,
                                 const ModalOptions& options) {
  options.validate();
  check_motion(ag);
  ModalResponse r;
  const std::size_t n = ag.size(), N = static_cast<std::size_t>(options.modes);
  auto modes2 = sloshing_modes(tank, depth, 2 * options.modes);  // 2N for the truncation check
  const auto A = modal_accelerations(modes2, ag, options);
  r.impulsive = impulsive_properties(tank, depth);
  r.liquid_mass = tank.liquid_mass(depth, options.density);
  r.t.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.t[i] = ag.time(i);
  r.ag = ag.values;

  const double half = tank.half_extent_x(), m = r.liquid_mass, H = depth;
  std::vector<double> ceta, cq, cme, cmi;
  r.truncation_error = 1.0;
  r.mass_truncation = 1.0 - r.impulsive.mass_ratio;
  for (std::size_t k = 0; k < modes2.size(); ++k) {
    const auto& md = modes2[k];
    ceta.push_back(half * md.wall_coefficient / kGravity);
    // Q = m_i a_g - sum m_cn A_n (sign: header comment), M likewise with h_cn / h'_cn.
    cq.push_back(-m * md.mass_ratio);
    cme.push_back(-m * md.mass_ratio * md.height_ebp_ratio * H);
    cmi.push_back(-m * md.mass_ratio * md.height_ibp_ratio * H);
    if (k < N) {
      r.truncation_error -= md.wall_coefficient;
      r.mass_truncation -= md.mass_ratio;
    }
  }
  r.eta_pos = combine(A, ceta, N, n);
  const double peak2 = peak_abs(combine(A, ceta, modes2.size(), n));
  r.eta_peak_change_2n = peak2 - peak_abs(r.eta_pos);
  r.eta_neg.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.eta_neg[i] = -r.eta_pos[i];  // antisymmetric modes only
  r.base_shear = combine(A, cq, N, n);
  r.moment_ebp = combine(A, cme, N, n);
  r.moment_ibp = combine(A, cmi, N, n);
  const double mi = m * r.impulsive.mass_ratio;
  for (std::size_t i = 0; i < n; ++i) {
    r.base_shear[i] += mi * ag.values[i];
    r.moment_ebp[i] += mi * r.impulsive.height_ebp_ratio * H * ag.values[i];
    r.moment_ibp[i] += mi * r.impulsive.height_ibp_ratio * H * ag.values[i];
  }
  r.A.assign(A.begin(), A.begin() + static_cast<std::ptrdiff_t>(N));
  modes2.resize(N);
  r.modes = std::move(modes2);
  return r;
}

std::vector<double> wall_elevation(const Tank& tank, double depth, const TimeSeries& ag,
                                   const ModalOptions& options, double x, double y) {
  options.validate();
  check_motion(ag);
  check_point(tank, depth, x, y, depth);
  const auto modes = sloshing_modes(tank, depth, options.modes);
  const auto A = modal_accelerations(modes, ag, options);
  std::vector<double> c;
  for (const auto& md : modes) c.push_back(surface_shape(tank, md, x, y) / kGravity);
  return combine(A, c, modes.size(), ag.size());
}

PressureHistory pressure_history(const Tank& tank, double depth, const TimeSeries& ag,
                                 const ModalOptions& options, double x, double y, double z,
                                 int impulsive_terms) {
  options.validate();
  check_motion(ag);
  check_point(tank, depth, x, y, z);
  if (impulsive_terms < 1) throw InputError("impulsive_terms must be at least 1");
  const auto modes = sloshing_modes(tank, depth, options.modes);
  const auto A = modal_accelerations(modes, ag, options);
  const double rho = options.density;
  // Convective: p_c = rho sum shape_n(x,y) cosh(k_n z)/cosh(k_n H) A_n, which equals rho g eta at z = H.
  std::vector<double> c;
  for (const auto& md : modes)
    c.push_back(rho * surface_shape(tank, md, x, y) * std::exp(md.k * (z - depth)) *
                (1.0 + std::exp(-2.0 * md.k * z)) / (1.0 + std::exp(-2.0 * md.k * depth)));
  PressureHistory p;
  p.convective = combine(A, c, modes.size(), ag.size());
  const double shape = impulsive_pressure_shape(tank, depth, x, y, z, impulsive_terms);
  p.impulsive.resize(ag.size());
  for (std::size_t i = 0; i < ag.size(); ++i) p.impulsive[i] = -rho * ag.values[i] * shape;
  return p;
}

}  // namespace slosh::analytic
