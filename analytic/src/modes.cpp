// Natural sloshing modes and the exact rigid (impulsive) series of a rigid tank (docs/analytic.md §2.2,
// §2.3).
#include <cmath>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/error.hpp"

namespace slosh::analytic {
namespace {

double j1prime(double x, void* /*unused*/) { return gsl_sf_bessel_J0(x) - gsl_sf_bessel_J1(x) / x; }

// Brent's method on a bracket [lo, hi] with a sign change; |x - root| < 1e-13.
double brent_root(double lo, double hi) {
  gsl_function f{&j1prime, nullptr};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &f, lo, hi);
  double root = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    gsl_root_fsolver_iterate(s);
    root = gsl_root_fsolver_root(s);
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s), gsl_root_fsolver_x_upper(s), 1e-13, 0.0) ==
        GSL_SUCCESS)
      break;
  }
  gsl_root_fsolver_free(s);
  return root;
}

// Stable forms of (cosh x - beta)/(x sinh x) = (coth x - beta/sinh x)/x for large x (no overflow).
double height_term(double x, double beta) { return (1.0 / std::tanh(x) - beta / std::sinh(x)) / x; }

SloshingMode box_mode(const Tank& tank, double depth, int n) {
  SloshingMode m;
  m.n = n;
  m.excited = (n % 2) == 1;
  m.k = n * kPi / tank.length;
  const double kh = m.k * depth;
  m.omega = std::sqrt(kGravity * m.k * std::tanh(kh));  // docs/analytic.md §2.2: w^2 = g k tanh(kH)
  m.period = 2.0 * kPi / m.omega;
  if (m.excited) {
    const double n2pi2 = static_cast<double>(n) * n * kPi * kPi;
    m.wall_coefficient = 8.0 / n2pi2;
    m.mass_ratio = 8.0 * std::tanh(kh) / (n2pi2 * n * kPi * depth / tank.length);
    m.height_ebp_ratio = 1.0 - height_term(kh, 1.0);
    m.height_ibp_ratio = 1.0 - height_term(kh, 2.0);
  }
  return m;
}

SloshingMode cylinder_mode(const Tank& tank, double depth, int n, double lambda) {
  SloshingMode m;
  m.n = n;
  m.excited = true;
  m.k = lambda / tank.radius;
  const double lg = lambda * depth / tank.radius;       // lambda_n * gamma
  m.omega = std::sqrt(kGravity * m.k * std::tanh(lg));  // docs/analytic.md §2.3
  m.period = 2.0 * kPi / m.omega;
  m.wall_coefficient = 2.0 / (lambda * lambda - 1.0);
  m.mass_ratio = 2.0 * std::tanh(lg) / (lg * (lambda * lambda - 1.0));
  m.height_ebp_ratio = 1.0 - height_term(lg, 1.0);
  m.height_ibp_ratio = 1.0 - height_term(lg, 2.0);
  return m;
}

void check_request(const Tank& tank, double depth, int n_modes) {
  tank.validate();
  tank.validate_fill(depth);
  if (n_modes < 1 || n_modes > 100000)
    throw InputError(fmt::format("number of modes {} must be between 1 and 100000", n_modes));
}

}  // namespace

std::vector<double> j1prime_zeros(int n) {
  if (n < 0) throw InputError(fmt::format("number of J1' zeros {} must be non-negative", n));
  std::vector<double> z;
  z.reserve(static_cast<std::size_t>(n));
  // Consecutive zeros are ~pi apart (first at 1.84): a scan step of 0.25 cannot skip a sign change.
  const double step = 0.25;
  double a = 0.5, fa = j1prime(a, nullptr);
  while (static_cast<int>(z.size()) < n) {
    const double b = a + step, fb = j1prime(b, nullptr);
    if ((fa < 0.0) != (fb < 0.0)) z.push_back(brent_root(a, b));
    a = b;
    fa = fb;
  }
  return z;
}

std::vector<SloshingMode> sloshing_modes(const Tank& tank, double depth, int n_modes) {
  check_request(tank, depth, n_modes);
  std::vector<SloshingMode> modes;
  modes.reserve(static_cast<std::size_t>(n_modes));
  if (tank.is_box()) {
    for (int i = 0; i < n_modes; ++i) modes.push_back(box_mode(tank, depth, 2 * i + 1));
  } else {
    const auto lam = j1prime_zeros(n_modes);
    for (int i = 0; i < n_modes; ++i)
      modes.push_back(cylinder_mode(tank, depth, i + 1, lam[static_cast<std::size_t>(i)]));
  }
  return modes;
}

std::vector<SloshingMode> natural_modes(const Tank& tank, double depth, int n_modes) {
  check_request(tank, depth, n_modes);
  if (!tank.is_box()) return sloshing_modes(tank, depth, n_modes);
  std::vector<SloshingMode> modes;
  for (int n = 1; n <= n_modes; ++n) modes.push_back(box_mode(tank, depth, n));
  return modes;
}

namespace {

// Sums of the impulsive series (docs/analytic.md §2.2 box, §2.3 cylinder) over m = 0..kTerms-1, with the
// leading-order tail sum_{m>=M} f(m) ~ integral from M - 1/2 (midpoint rule) added to the slowly
// converging non-alternating sums. Remaining error O(M^-4) ~ 1e-13 relative for M = 1500 (the unit test
// compares with a 40000-term brute-force sum).
constexpr int kTerms = 1500;

// Box: t_m = tanh(nu L/(2H)); sums S3 = sum t/nu^3, Sh = sum t nu^-2 (1/nu - (-1)^m/nu^2),
// Sb = sum (-1)^m [2/nu^3 - 4 (H/L) t/nu^4] (base-pressure moment, derived from p_i(x,0) of §2.2).
ImpulsiveProperties box_impulsive(const Tank& tank, double depth) {
  const double a = tank.length / (2.0 * depth), hl = depth / tank.length;
  double s3 = 0, sh = 0, sb = 0;
  for (int m = 0; m < kTerms; ++m) {
    const double nu = (2 * m + 1) * kPi / 2.0, sg = (m % 2) ? -1.0 : 1.0;
    const double t = std::tanh(nu * a), nu2 = nu * nu, nu3 = nu2 * nu;
    s3 += t / nu3;
    sh += t / nu2 * (1.0 / nu - sg / nu2);
    sb += sg * (2.0 / nu3 - 4.0 * hl * t / (nu2 * nu2));
  }
  const double nu0 = kTerms * kPi;                     // nu at m = M - 1/2
  const double tail3 = 1.0 / (2.0 * kPi * nu0 * nu0);  // integral of nu^-3 dm, t -> 1
  s3 += tail3;
  sh += tail3;
  ImpulsiveProperties p;
  p.mass_ratio = 4.0 * hl * s3;  // m_i/m = (4H/L) sum t/nu^3
  p.height_ebp_ratio = sh / s3;
  // IBP: m_i h'_i = m_i h_i + B int x p_i(x,0) dx / a_g; divided by m H this adds Sb.
  p.height_ibp_ratio = p.height_ebp_ratio + sb / p.mass_ratio;
  return p;
}

// Cylinder, x = nu/gamma: r = I1(x)/I1'(x) (scaled Bessel functions, I1' = I0 - I1/x), q = I2(x)/I1'(x).
ImpulsiveProperties cylinder_impulsive(const Tank& tank, double depth) {
  const double gamma = depth / tank.radius;
  double s3 = 0, sh = 0, sb = 0;
  for (int m = 0; m < kTerms; ++m) {
    const double nu = (2 * m + 1) * kPi / 2.0, sg = (m % 2) ? -1.0 : 1.0, x = nu / gamma;
    const double i0 = gsl_sf_bessel_I0_scaled(x), i1 = gsl_sf_bessel_I1_scaled(x);
    // I2 = I0 - (2/x) I1 (recurrence; cancellation costs < 2 digits for x >= 1), direct below.
    const double i2 = x < 1.0 ? gsl_sf_bessel_In_scaled(2, x) : i0 - 2.0 * i1 / x, i1p = i0 - i1 / x;
    const double r = i1 / i1p, q = i2 / i1p, nu2 = nu * nu, nu3 = nu2 * nu;
    s3 += r / nu3;
    sh += r / nu2 * (1.0 / nu - sg / nu2);
    sb += sg * q / nu3;
  }
  // Tail: r ~ 1 + gamma/(2 nu) for large nu/gamma (asymptotic I_n expansions).
  const double nu0 = kTerms * kPi;
  const double tail = 1.0 / (2.0 * kPi * nu0 * nu0) + 0.5 * gamma / (3.0 * kPi * nu0 * nu0 * nu0);
  s3 += tail;
  sh += tail;
  ImpulsiveProperties p;
  p.mass_ratio = 2.0 * gamma * s3;  // m_i/m = 2 gamma sum r/nu^3
  p.height_ebp_ratio = sh / s3;
  p.height_ibp_ratio = p.height_ebp_ratio + sb / (gamma * s3);  // docs/analytic.md §2.3 h'_i
  return p;
}

}  // namespace

ImpulsiveProperties impulsive_properties(const Tank& tank, double depth) {
  tank.validate();
  tank.validate_fill(depth);
  return tank.is_box() ? box_impulsive(tank, depth) : cylinder_impulsive(tank, depth);
}

}  // namespace slosh::analytic
