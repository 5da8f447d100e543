// Unit tests of the damping estimates of slosh::pipeline_analysis (fit_damped_sinusoid, fit_energy_decay)
// on signals generated here from stated parameters: the expected values are those parameters.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "slosh/pipeline/analysis.hpp"
#include "slosh/pipeline/probes.hpp"

namespace an = slosh::pipeline::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;

// x(t) = A exp(-zeta wn t) cos(wd t + phi) + c, and its kinetic energy per unit mass v^2 / 2.
struct Oscillator {
  double period = 1.3, zeta = 0.04, amplitude = 0.03, phase = 0.4, offset = 0.002;
  double wd() const { return 2 * kPi / period; }
  double sigma() const { return zeta * wd() / std::sqrt(1 - zeta * zeta); }
  double x(double t) const {
    return amplitude * std::exp(-sigma() * t) * std::cos(wd() * t + phase) + offset;
  }
  double v(double t) const {
    const double e = amplitude * std::exp(-sigma() * t);
    return -e * (sigma() * std::cos(wd() * t + phase) + wd() * std::sin(wd() * t + phase));
  }
};
}  // namespace

TEST_CASE("fit_damped_sinusoid: recovers the period and damping of a clean damped oscillation") {
  const Oscillator o;
  std::vector<double> t, y;
  for (int i = 0; i <= 500; ++i) t.push_back(0.01 * i), y.push_back(o.x(0.01 * i));
  // Started 10 % off in period and a factor 2 off in damping.
  const auto f = an::fit_damped_sinusoid(t, y, 1.1 * o.period, 2 * o.zeta);
  CHECK(f.converged);
  // Noise-free data: the least-squares optimum is the generating parameters, to the fit's xtol (1e-10).
  CHECK(f.period == doctest::Approx(o.period).epsilon(1e-8));
  CHECK(f.damping == doctest::Approx(o.zeta).epsilon(1e-7));
  CHECK(f.amplitude == doctest::Approx(o.amplitude).epsilon(1e-7));
  CHECK(f.offset == doctest::Approx(o.offset).epsilon(1e-6));
  CHECK(f.rms_residual < 1e-8);  // xtol 1e-10 on the phase w t, which reaches 25 rad at t = 5 s
}

TEST_CASE("fit_damped_sinusoid: with noise, the estimates lie within their stated standard errors") {
  const Oscillator o;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02 * o.amplitude);
  std::vector<double> t, y;
  for (int i = 0; i <= 800; ++i) t.push_back(0.005 * i), y.push_back(o.x(0.005 * i) + noise(rng));
  const auto f = an::fit_damped_sinusoid(t, y, o.period, 0.1);
  CHECK(f.converged);
  // 4 standard errors: a 6e-5 chance per estimate for a Gaussian estimator.
  CHECK(std::abs(f.period - o.period) < 4 * f.period_se);
  CHECK(std::abs(f.damping - o.zeta) < 4 * f.damping_se);
  // The errors are small, not just wide: sigma_T ~ noise / (A w sqrt(n)) scale.
  CHECK(f.period_se < 1e-3 * o.period);
  CHECK(f.damping_se < 0.05 * o.zeta);
  // rms residual = the noise (0.02 A) over max|y|, and max|y| lies between 0.9 A and 1.2 A here.
  CHECK(f.rms_residual > 0.015);
  CHECK(f.rms_residual < 0.025);
}

TEST_CASE("fit_damped_sinusoid: too few samples or no period give NaN, not a number") {
  const std::vector<double> t{0, 1, 2}, y{1, 0, -1};
  const auto f = an::fit_damped_sinusoid(t, y, 1.0, 0.05);
  CHECK_FALSE(f.converged);
  CHECK(std::isnan(f.damping));
  CHECK(std::isnan(an::fit_damped_sinusoid(t, y, 0.0, 0.05).period));
  // A flat signal has nothing to fit (and a singular Jacobian), a non-finite one is refused.
  std::vector<double> tl, flat, holed;
  for (int i = 0; i < 100; ++i)
    tl.push_back(0.01 * i), flat.push_back(0.25), holed.push_back(std::sin(i * 0.1));
  holed[50] = std::nan("");
  CHECK(std::isnan(an::fit_damped_sinusoid(tl, flat, 0.5, 0.05).damping));
  CHECK(std::isnan(an::fit_damped_sinusoid(tl, holed, 0.5, 0.05).damping));
}

TEST_CASE("fit_energy_decay: the kinetic energy's peaks decay at twice the amplitude's rate") {
  Oscillator o;
  o.offset = 0;
  std::vector<double> t, e;
  for (int i = 0; i <= 4000; ++i) {
    const double ti = 0.001 * i, v = o.v(ti);
    t.push_back(ti), e.push_back(0.5 * v * v);
  }
  const auto d = an::fit_energy_decay(t, e, o.period);
  // v^2 = A^2 (sigma^2 + wd^2) exp(-2 sigma t) cos^2(wd t + phi - psi): its maxima are T/2 apart and decay
  // by exactly exp(-sigma T); the 1 ms sampling moves a peak by < (2 wd dt)^2 / 8 = 1e-5 of its value.
  CHECK(d.peaks >= 5);
  CHECK(d.damping == doctest::Approx(o.zeta).epsilon(1e-3));
  CHECK(std::isnan(an::fit_energy_decay(t, e, 0.0).damping));
}

TEST_CASE("fit_released_tilt and estimate_damping on probes that hold only the wall elevations") {
  // The study's free decay reads t and the two wall lines only (stage_cases.cpp, free_decay_measure); the
  // other columns are empty. eta+- = c +- x(t): the antisymmetric part is x without its offset.
  Oscillator o;
  o.offset = 0;
  an::Probes p;
  for (int i = 0; i <= 800; ++i) {
    const double t = 0.01 * i;
    p.t.push_back(t), p.eta_pos.push_back(0.002 + o.x(t)), p.eta_neg.push_back(0.002 - o.x(t));
  }
  const auto f = an::fit_released_tilt(p, o.period);
  // Crossings linear between samples 0.01 s apart, and half-cycle peaks read at samples: (w dt)^2 / 2 =
  // 0.1 % per peak.
  CHECK(f.period == doctest::Approx(o.period).epsilon(1e-3));
  CHECK(f.damping == doctest::Approx(o.zeta).epsilon(0.02));
  const auto e = an::estimate_damping(p, 0.5 * o.period, o.period, o.zeta);
  CHECK(e.eta.damping == doctest::Approx(o.zeta).epsilon(1e-6));
  CHECK(std::isnan(e.shear.damping));  // no base shear read: no estimate, not a crash
}
