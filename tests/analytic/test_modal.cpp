// Modal time history against closed forms (docs/analytic.md §2.1), the quasi-static limit, convergence in the
// number of modes, the pressure series, and thread-count independence.
#include <algorithm>
#include <array>
#include <cmath>

#include <doctest/doctest.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/parallel.hpp"

using namespace slosh;
using namespace slosh::analytic;

namespace {
TimeSeries sampled(double dt, double duration, double (*f)(double, double), double p) {
  TimeSeries ts;
  ts.dt = dt;
  const auto n = static_cast<std::size_t>(std::llround(duration / dt)) + 1;
  for (std::size_t i = 0; i < n; ++i) ts.values.push_back(f(static_cast<double>(i) * dt, p));
  return ts;
}
double sine(double t, double w) { return 0.8 * std::sin(w * t); }  // a0 = 0.8 m/s^2

// A deterministic broadband motion (sum of incommensurate sines with an envelope), m/s^2.
double broadband(double t, double /*unused*/) {
  const double env = t < 2.0 ? t / 2.0 : std::exp(-(t - 2.0) / 6.0);
  return env * (1.5 * std::sin(3.1 * t) + 1.1 * std::sin(7.3 * t + 0.4) + 0.9 * std::sin(13.7 * t + 1.1) +
                0.6 * std::sin(23.9 * t + 2.0));
}

// Closed-form undamped D_n (docs/analytic.md §2.1) for a_g = a0 sin(W t), times w^2.
double closed_A(double t, double w, double W, double a0) {
  if (W == w) return -a0 / 2.0 * (std::sin(w * t) - w * t * std::cos(w * t));
  return -a0 * w * w / (w * w - W * W) * (std::sin(W * t) - W / w * std::sin(w * t));
}

void check_harmonic(const Tank& t, double H, bool resonant) {
  ModalOptions opt;
  opt.modes = 4;
  opt.damping = 0.0;
  const auto modes = sloshing_modes(t, H, 1);
  const double W = resonant ? modes[0].omega : 0.7 * modes[0].omega, dt = 1e-3, dur = 20.0, a0 = 0.8;
  const auto ag = sampled(dt, dur, sine, W);
  const auto r = modal_time_history(t, H, ag, opt);
  // Nigam-Jennings is exact for piecewise-linear a_g; the only error is the linear interpolation of
  // the sine, |e| <= a0 W^2 dt^2 / 8, and an undamped oscillator turns a forcing error e into
  // |dD| <= int |e| |sin(w s)|/w ds <= |e|max t / w, i.e. |dA| <= w t a0 W^2 dt^2 / 8 (+ round-off).
  double eta_err = 0.0, eta_bound = 0.0;
  for (std::size_t k = 0; k < r.modes.size(); ++k) {
    const double w = r.modes[k].omega, Wk = (resonant && k == 0) ? w : W;
    for (std::size_t i = 0; i < ag.size(); i += 7) {
      const double tt = r.t[i];
      const double bound = w * tt * a0 * W * W * dt * dt / 8.0 + 1e-9;
      CHECK(std::abs(r.A[k][i] - closed_A(tt, w, Wk, a0)) <= bound);
    }
  }
  for (std::size_t i = 0; i < ag.size(); i += 7) {
    double eta = 0.0, bound = 1e-9;
    for (const auto& m : r.modes) {
      const double Wk = (resonant && m.n == r.modes[0].n) ? m.omega : W;
      eta += t.half_extent_x() * m.wall_coefficient * closed_A(r.t[i], m.omega, Wk, a0) / kGravity;
      bound +=
          t.half_extent_x() * m.wall_coefficient * m.omega * r.t[i] * a0 * W * W * dt * dt / 8.0 / kGravity;
    }
    eta_err = std::max(eta_err, std::abs(r.eta_pos[i] - eta));
    eta_bound = std::max(eta_bound, bound);
    CHECK(std::abs(r.eta_pos[i] - eta) <= bound);
    CHECK(r.eta_neg[i] == -r.eta_pos[i]);
  }
  MESSAGE(t.spec() << (resonant ? " resonant" : " off-resonance") << ": max |eta - closed form| = " << eta_err
                   << " m (bound " << eta_bound << " m)");
}

// Smooth ramp to a0 over 10 s, then hold; with 10 % damping the start-up transient decays by
// exp(-0.1 w1 30 s) < 1e-4 (w1 > 3 rad/s) by t = 40 s.
double ramp(double t, double a0) { return t < 10.0 ? a0 * 0.5 * (1.0 - std::cos(kPi * t / 10.0)) : a0; }
}  // namespace

TEST_CASE("harmonic base motion, off resonance: modal integration vs closed form (docs/analytic.md §2.1)") {
  check_harmonic(Tank::parse("box:L=3,B=3,H=3"), 2.0, false);
  check_harmonic(Tank::parse("cylinder:R=1.744,H=3"), 2.0, false);
}

TEST_CASE("harmonic base motion at resonance: linear growth matches the closed form") {
  check_harmonic(Tank::parse("box:L=3,B=3,H=3"), 2.0, true);
  check_harmonic(Tank::parse("cylinder:R=1.744,H=3"), 2.85, true);
}

TEST_CASE("quasi-static limit: eta = -x a_g/g, Q = m a_g, M = m a_g H/2") {
  // Sign: with the -a_g forcing of §2.1 a tank accelerating towards +x lowers the +x wall, so the
  // static tilt is eta = -x a_g/g (docs/analytic.md §2.2 writes x a_g/g as a magnitude).
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    const double H = 2.0, a0 = 1.2;
    ModalOptions opt;
    opt.modes = 200;
    opt.damping = 0.1;
    const auto ag = sampled(0.02, 40.0, ramp, a0);
    const auto r = modal_time_history(t, H, ag, opt);
    const std::size_t e = ag.size() - 1;
    const double half = t.half_extent_x(), transient = 1e-4;
    // Wall: the N-mode static value is -(L/2 or R)(a0/g)(1 - truncation_error).
    CHECK(r.eta_pos[e] ==
          doctest::Approx(-half * a0 / kGravity * (1.0 - r.truncation_error)).epsilon(transient));
    CHECK(r.truncation_error < 2.0 / (kPi * kPi * 200) * 1.01);
    // Q and M: the static value misses only the omitted convective mass (mass_truncation, < 1e-5 here).
    CHECK(r.base_shear[e] ==
          doctest::Approx(r.liquid_mass * a0 * (1.0 - r.mass_truncation)).epsilon(transient));
    CHECK(r.mass_truncation < 1e-5);
    CHECK(r.moment_ebp[e] == doctest::Approx(r.liquid_mass * a0 * H / 2.0).epsilon(transient + 1e-5));
    // Interior points: the Fourier / Dini partial sums of x converge like 1/N away from the wall;
    // 200 modes leave < 1e-3 of the local value at |x| <= 0.8 half (measured convergence: 2e-4).
    for (double f : {-0.8, -0.3, 0.5}) {
      const auto eta = wall_elevation(t, H, ag, opt, f * half, 0.0);
      CHECK(eta.back() == doctest::Approx(-f * half * a0 / kGravity).epsilon(1e-3));
    }
  }
}

TEST_CASE("pressure series: quasi-static pressure is -rho a_g x everywhere (impulsive + convective)") {
  // Derived from the tilted rigid liquid: the dynamic pressure is -rho a_g x at every point. This checks
  // both series (200 impulsive terms, 200 modes) at z <= 0.9 H, where the convective series converges
  // like exp(-k_n 0.1 H)/n^2 and the impulsive like nu^-3: < 1e-4 of rho a_g L/2.
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    const double H = 2.0, a0 = 1.2, half = t.half_extent_x();
    ModalOptions opt;
    opt.modes = 200;
    opt.damping = 0.1;
    const auto ag = sampled(0.02, 40.0, ramp, a0);
    for (auto [x, y, z] : {std::array<double, 3>{half, 0.0, 0.0},
                           {half, 0.0, 1.0},
                           {-0.4 * half, 0.2 * half, 0.0},
                           {0.6 * half, -0.3 * half, 1.8}}) {
      if (!t.is_box() && std::hypot(x, y) > half) continue;
      const auto p = pressure_history(t, H, ag, opt, x, y, z);
      const double total = p.impulsive.back() + p.convective.back();
      CHECK(std::abs(total - (-1000.0 * a0 * x)) < 1e-4 * 1000.0 * a0 * half);
    }
    // Impulsive pressure vanishes at the free surface (p = 0 at z = H) and the wall value converges in
    // the number of terms: 200 vs 800 terms differ by < 1e-5 of L/2 (tail ~ 2/nu^3 summed).
    CHECK(std::abs(impulsive_pressure_shape(t, H, half, 0.0, H)) < 1e-12);
    CHECK(std::abs(impulsive_pressure_shape(t, H, half, 0.0, 0.3, 200) -
                   impulsive_pressure_shape(t, H, half, 0.0, 0.3, 800)) < 1e-5 * half);
  }
}

TEST_CASE("convergence in the number of modes: error vs 128 modes within the omitted-mode bound") {
  // |eta_N - eta_128| <= (L/2) sum_{N<=k<128} c_k max|A_k| / g (triangle inequality over the omitted modes);
  // the bound is a tail of positive terms, so it falls with N; the error must stay under it and fall overall.
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  const auto ag = sampled(0.005, 20.0, broadband, 0.0);
  ModalOptions ref_opt;
  ref_opt.modes = 128;
  const auto ref = modal_time_history(t, 2.0, ag, ref_opt);
  std::vector<double> peakA;
  for (const auto& a : ref.A) {
    double m = 0.0;
    for (double v : a) m = std::max(m, std::abs(v));
    peakA.push_back(m);
  }
  double err1 = 0.0, err = 0.0;
  for (int N : {1, 2, 4, 8, 16, 32}) {
    ModalOptions opt;
    opt.modes = N;
    const auto r = modal_time_history(t, 2.0, ag, opt);
    err = 0.0;
    for (std::size_t i = 0; i < ag.size(); ++i) err = std::max(err, std::abs(r.eta_pos[i] - ref.eta_pos[i]));
    double bound = 1e-12;
    for (std::size_t k = static_cast<std::size_t>(N); k < 128; ++k)
      bound += 1.5 * ref.modes[k].wall_coefficient * peakA[k] / kGravity;
    MESSAGE("N = " << N << ": max|eta_N - eta_128| = " << err << " m, bound " << bound << " m, truncation "
                   << r.truncation_error << ", peak change N->2N " << r.eta_peak_change_2n << " m");
    CHECK(err <= bound);
    if (N == 1) err1 = err;
  }
  CHECK(err < 0.1 * err1);
}

TEST_CASE("results independent of the thread count") {
  const Tank t = Tank::parse("cylinder:R=1.744,H=3");
  const auto ag = sampled(0.005, 20.0, broadband, 0.0);
  ModalOptions opt;
  opt.modes = 12;
  const auto r1 = with_threads(1, [&] { return modal_time_history(t, 2.0, ag, opt); });
  const auto r2 = with_threads(2, [&] { return modal_time_history(t, 2.0, ag, opt); });
  CHECK(r1.eta_pos == r2.eta_pos);
  CHECK(r1.base_shear == r2.base_shear);
  CHECK(r1.moment_ibp == r2.moment_ibp);
}

TEST_CASE("options and inputs are validated") {
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  const auto ag = sampled(0.01, 1.0, broadband, 0.0);
  ModalOptions bad;
  bad.modes = 0;
  CHECK_THROWS_AS(bad.validate(), InputError);
  bad = {};
  bad.damping = 1.0;
  CHECK_THROWS_AS(bad.validate(), InputError);
  bad = {};
  bad.mode_damping = {0.01, -0.1};
  CHECK_THROWS_AS(bad.validate(), InputError);
  ModalOptions ok;
  CHECK_THROWS_AS(wall_elevation(t, 2.0, ag, ok, 1.6, 0.0), InputError);         // outside |x| <= 1.5
  CHECK_THROWS_AS(pressure_history(t, 2.0, ag, ok, 0.0, 0.0, 2.5), InputError);  // above the surface
  TimeSeries g = ag;
  g.units = "g";
  CHECK_THROWS_AS(modal_time_history(t, 2.0, g, ok), InputError);
  CHECK_THROWS_AS(modal_time_history(t, 3.0, ag, ok), InputError);  // fill at the roof
}
