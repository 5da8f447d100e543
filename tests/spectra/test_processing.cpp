// Processing (filter vs its analytic response, baseline, scaling, resampling, units) and record metrics
// on signals with closed-form answers.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "slosh/common/units.hpp"
#include "slosh/spectra/fas.hpp"
#include "slosh/spectra/metrics.hpp"
#include "slosh/spectra/processing.hpp"

namespace sp = slosh::spectra;
using slosh::kPi;

namespace {
slosh::TimeSeries sine(double f, double dt, double duration, double amp = 1.0) {
  slosh::TimeSeries ts;
  ts.dt = dt;
  const auto n = static_cast<std::size_t>(std::llround(duration / dt)) + 1;
  for (std::size_t i = 0; i < n; ++i)
    ts.values.push_back(amp * std::sin(2 * kPi * f * dt * static_cast<double>(i)));
  return ts;
}

/// Amplitude of the f component over samples [lo, hi) by least squares on sin and cos.
double amplitude(const slosh::TimeSeries& ts, double f, std::size_t lo, std::size_t hi) {
  double ss = 0, cc = 0, sc = 0, ys = 0, yc = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    const double t = ts.dt * static_cast<double>(i), s = std::sin(2 * kPi * f * t),
                 c = std::cos(2 * kPi * f * t);
    ss += s * s, cc += c * c, sc += s * c, ys += ts.values[i] * s, yc += ts.values[i] * c;
  }
  const double det = ss * cc - sc * sc;
  const double a = (ys * cc - yc * sc) / det, b = (yc * ss - ys * sc) / det;
  return std::hypot(a, b);
}
}  // namespace

TEST_CASE("Butterworth band-pass matches its analytic magnitude response (causal and zero-phase)") {
  sp::ButterworthOptions o;
  o.order = 4;
  o.f_low = 0.1;
  o.f_high = 20.0;
  const double dt = 0.01;
  double worst = 0;
  for (double f : {0.05, 0.1, 0.3, 2.0, 15.0, 20.0, 30.0}) {
    for (bool zp : {false, true}) {
      o.zero_phase = zp;
      auto ts = sine(f, dt, 400.0);
      sp::butterworth(ts, o);
      // Middle 200 s: start-up transients (time constant ~ order/(2 pi f_low) ~ 6 s) have died out.
      const double got = amplitude(ts, f, 10000, 30000);
      const double g = sp::butterworth_gain(o, dt, f);
      const double want = zp ? g * g : g;
      worst = std::max(worst, std::abs(got - want) / want);
      CAPTURE(f);
      CAPTURE(zp);
      CHECK(got == doctest::Approx(want).epsilon(1e-3));  // residual transient + fit leakage, measured < 1e-4
    }
  }
  std::printf("Butterworth: worst rel error vs analytic |H| %.2e\n", worst);
  CHECK(sp::butterworth_gain(o, dt, 0.1) ==
        doctest::Approx(std::sqrt(0.5)).epsilon(1e-3));  // -3 dB at the corner
  o.f_low = 60;
  CHECK_THROWS_AS(o.validate(dt), slosh::InputError);
}

TEST_CASE("baseline removal, PGA scaling, units and linear resampling") {
  slosh::TimeSeries ts;
  ts.dt = 0.5;
  ts.values = {1.0, 3.0, 5.0, 7.0};  // 1 + 4 t
  auto lin = ts;
  sp::remove_baseline(lin, sp::Baseline::Linear);
  for (double v : lin.values) CHECK(std::abs(v) < 1e-12);
  auto mean = ts;
  sp::remove_baseline(mean, sp::Baseline::Mean);
  CHECK(mean.values.front() == doctest::Approx(-3.0));
  auto sc = ts;
  CHECK(sp::scale_to_pga(sc, 0.6 * slosh::kGravity) == doctest::Approx(0.6 * slosh::kGravity / 7.0));
  CHECK(sc.peak_abs() == doctest::Approx(0.6 * slosh::kGravity));
  auto g = ts;
  sp::convert_units(g, slosh::AccelUnit::G);
  CHECK(g.units == "g");
  CHECK(g.values[3] == doctest::Approx(7.0 / slosh::kGravity));
  const auto r = sp::resample_linear(ts, 0.25);
  CHECK(r.values == std::vector<double>{1, 2, 3, 4, 5, 6, 7});
}

TEST_CASE("record metrics of a stationary sine have closed forms") {
  // a = A sin(2 pi f t) over whole periods: PGA = A, Arias = pi/(2g) A^2 D/2, CAV = 2 A D/pi, PGV = A/(pi f)
  // (velocity from rest: (1 - cos)/(2 pi f) A), D5-95 = 0.9 D (Husid ~ linear).
  const double A = 2.0, f = 2.0, D = 20.0;
  const auto ts = sine(f, 0.001, D, A);
  const auto m = sp::record_metrics(ts);
  CHECK(m.pga == doctest::Approx(A).epsilon(1e-6));
  CHECK(m.arias == doctest::Approx(kPi / (2 * slosh::kGravity) * A * A * D / 2).epsilon(1e-4));
  CHECK(m.cav == doctest::Approx(2 * A * D / kPi).epsilon(1e-4));
  CHECK(m.pgv == doctest::Approx(A / (kPi * f)).epsilon(1e-4));
  CHECK(m.d5_95 == doctest::Approx(0.9 * D).epsilon(2e-3));  // Husid wiggles by one half-period / D
  CHECK(m.d5_75 == doctest::Approx(0.7 * D).epsilon(2e-3));
  CHECK(m.predominant_period == doctest::Approx(1 / f).epsilon(0.04));  // 200 log periods 0.02-10 s: step 3 %
  CHECK(m.mean_period == doctest::Approx(1 / f).epsilon(1e-3));
}

TEST_CASE("Arias times of a step in amplitude, on the record's own clock") {
  // a = 1 for t < 10 s, 3 from 10 s (to 20 s), sampled every 0.01 s: the trapezoidal Husid curve is t up to
  // 9.99 s, 10.04 at 10 s (the step's interval: 0.01 (1 + 9) / 2), then 10.04 + 9 (t - 10); of 100.04 in all.
  // 5 %: 5.002 at t = 5.002 s; 95 %: 95.038 at t = 10 + 84.998 / 9 s; both on the record's clock (t0 2 s).
  slosh::TimeSeries ts;
  ts.dt = 0.01, ts.t0 = 2.0;
  for (int i = 0; i <= 2000; ++i) ts.values.push_back(i < 1000 ? 1.0 : 3.0);
  CHECK(sp::arias_time(ts, 0.05) == doctest::Approx(2.0 + 5.002).epsilon(1e-9));
  CHECK(sp::arias_time(ts, 0.95) == doctest::Approx(2.0 + 10.0 + 84.998 / 9.0).epsilon(1e-9));
  CHECK_THROWS_AS(sp::arias_time(slosh::TimeSeries{}, 0.05), slosh::InputError);
}

TEST_CASE("Fourier amplitude of a sine and Konno-Ohmachi smoothing of a flat spectrum") {
  const auto ts = sine(5.0, 0.01, 9.99, 1.0);  // 1000 samples, 50 whole periods
  const auto s = sp::fourier_amplitude(ts);
  // |dt DFT| of A sin at an exact bin = A N dt / 2.
  CHECK(s.amp[50] == doctest::Approx(1000 * 0.01 / 2).epsilon(1e-3));
  std::vector<double> flat(s.freq.size(), 3.0);
  const auto sm = sp::konno_ohmachi(s.freq, flat, 40, {0.5, 5.0, 20.0});
  for (double v : sm) CHECK(v == doctest::Approx(3.0).epsilon(1e-12));
}
