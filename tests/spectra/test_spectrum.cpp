// Response spectra against closed forms, the scalar recurrence, and the CSV / period-list contract.
#include <doctest/doctest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "slosh/common/io.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/sdof.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/spectrum_io.hpp"
#include "temp_files.hpp"

namespace sp = slosh::spectra;
using slosh::kPi;

namespace {
slosh::TimeSeries series(double dt, std::size_t n, double (*f)(double)) {
  slosh::TimeSeries ts;
  ts.dt = dt;
  for (std::size_t i = 0; i < n; ++i) ts.values.push_back(f(dt * static_cast<double>(i)));
  return ts;
}
/// A few sinusoids <= 4.1 Hz under a Hann envelope over 0-30 s (starts and ends at zero: no steps).
double band_limited(double t) {
  const double env = std::pow(std::sin(kPi * std::min(t, 30.0) / 30.0), 2);
  return env * (std::sin(2 * kPi * 1.3 * t) + 0.5 * std::sin(2 * kPi * 4.1 * t + 0.3) -
                0.7 * std::cos(2 * kPi * 0.45 * t));
}
}  // namespace

TEST_CASE("step load: undamped peak displacement is 2/w^2 (exact recurrence)") {
  // a_g = -1 from t = 0: u = (1 - cos wt)/w^2, peak 2/w^2 at t = T/2, which is a sample (T/dt = 1000).
  const auto ts = series(0.001, 2001, [](double) { return -1.0; });
  sp::SpectrumOptions o;
  o.periods = {1.0};
  o.dampings = {0.0};
  o.short_period = sp::ShortPeriodMode::None;
  const auto s = sp::response_spectrum(ts, o);
  const double w = 2 * kPi;
  std::printf("step load: SD w^2/2 = %.15f\n", s[0].sd * w * w / 2);
  CHECK(s[0].sd == doctest::Approx(2.0 / (w * w)).epsilon(1e-10));  // round-off only
  CHECK(s[0].sv == doctest::Approx(1.0 / w).epsilon(
                       1e-6));  // max v = sin(wt)/w; sampled peak error 1-cos(pi dt/T) ~ 5e-6
}

TEST_CASE("harmonic resonance: steady amplitude 1/(2 zeta w^2), i.e. dynamic amplification 1/(2 zeta)") {
  const double T = 0.5, zeta = 0.05, w = 2 * kPi / T;
  slosh::TimeSeries ts;
  ts.dt = T / 200;
  for (int i = 0; i < 200 * 120; ++i) ts.values.push_back(std::sin(w * ts.dt * i));
  sp::SpectrumOptions o;
  o.periods = {T};
  o.dampings = {zeta};
  const auto s = sp::response_spectrum(ts, o);
  const double expect = 1.0 / (2 * zeta * w * w);
  // Bounds: the linear interpolant of the sine has fundamental gain sinc^2(dt/T) = 1 - 8e-5, and the peak
  // between samples is missed by <= 1 - cos(pi dt/T) = 1.2e-4; the start-up transient decays by
  // exp(-zeta w t) < 1e-16 after 120 periods, but its sum with the steady state peaks early. Tolerance 3e-4.
  std::printf("resonance: SD / (1/(2 zeta w^2)) = %.6f\n", s[0].sd / expect);
  CHECK(s[0].sd == doctest::Approx(expect).epsilon(3e-4));
}

TEST_CASE("PSA(T -> 0) tends to PGA") {
  const auto ts = series(0.01, 2000, band_limited);
  sp::SpectrumOptions o;
  o.periods = {0.002};
  o.dampings = {0.05};
  const auto s = sp::response_spectrum(ts, o);
  // Rigid oscillator: u ~ -a_g/w^2 (1 + O((f/f_osc)^2)); f <= 4.1 Hz vs 500 Hz gives < 1e-4. Tolerance 1e-3.
  std::printf("PSA(0.002 s)/PGA = %.6f, SA/PGA = %.6f\n", s[0].psa / ts.peak_abs(), s[0].sa / ts.peak_abs());
  CHECK(s[0].psa == doctest::Approx(ts.peak_abs()).epsilon(1e-3));
  CHECK(s[0].sa == doctest::Approx(ts.peak_abs()).epsilon(1e-3));
}

TEST_CASE("SIMD lanes equal the scalar recurrence for many mixed periods, dampings and sub-step counts") {
  std::mt19937_64 g(3);
  slosh::TimeSeries ts;
  ts.dt = 0.01;
  for (int i = 0; i < 1500; ++i) ts.values.push_back(std::normal_distribution<double>()(g));
  sp::SpectrumOptions o;
  o.periods = sp::parse_periods("0.01:8:37");
  o.dampings = {0.0, 0.005, 0.05, 0.2};
  for (auto mode : {sp::ShortPeriodMode::None, sp::ShortPeriodMode::LinearSubstep}) {
    o.short_period = mode;
    const auto s = sp::response_spectrum(ts, o);
    REQUIRE(s.size() == o.periods.size() * o.dampings.size());
    double worst = 0;
    for (const auto& p : s) {
      const int ns = mode == sp::ShortPeriodMode::None ? 1 : sp::substeps_for(p.period, ts.dt);
      std::vector<double> ag;
      for (std::size_t i = 0; i + 1 < ts.size(); ++i)
        for (int k = 0; k < ns; ++k) ag.push_back(ts.values[i] + (ts.values[i + 1] - ts.values[i]) * k / ns);
      ag.push_back(ts.values.back());
      std::vector<double> u, v;
      const double w = 2 * kPi / p.period;
      sp::sdof_response(ag, ts.dt / ns, w, p.damping, &u, &v);
      double sd = 0, sv = 0, sa = 0;
      for (std::size_t i = 0; i < u.size(); ++i) {
        sd = std::max(sd, std::abs(u[i]));
        sv = std::max(sv, std::abs(v[i]));
        sa = std::max(sa, std::abs(2 * p.damping * w * v[i] + w * w * u[i]));
      }
      worst = std::max({worst, std::abs(p.sd / sd - 1), std::abs(p.sv / sv - 1), std::abs(p.sa / sa - 1)});
    }
    // Same arithmetic up to FMA contraction in the SIMD clones: differences are round-off.
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("spectrum is identical with 1 and 2 threads") {
  const auto ts = series(0.005, 4000, band_limited);
  sp::SpectrumOptions o;
  o.periods = sp::default_periods();
  o.dampings = {0.005, 0.05};
  const auto a = slosh::with_threads(1, [&] { return sp::response_spectrum(ts, o); });
  const auto b = slosh::with_threads(2, [&] { return sp::response_spectrum(ts, o); });
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].sd == b[i].sd);
    CHECK(a[i].sa == b[i].sa);
    CHECK(a[i].sv == b[i].sv);
  }
}

TEST_CASE("FFT method agrees with NJ on a band-limited record at 0.5 % damping") {
  const auto ts = series(0.01, 3000, band_limited);
  sp::SpectrumOptions o;
  o.periods = {0.3, 0.77, 2.0};
  o.dampings = {0.005, 0.05};
  const auto nj = sp::response_spectrum(ts, o);
  o.method = sp::SpectrumMethod::Fft;
  const auto ff = sp::response_spectrum(ts, o);
  double worst = 0;
  for (std::size_t i = 0; i < nj.size(); ++i) worst = std::max(worst, std::abs(ff[i].sd / nj[i].sd - 1));
  // Inputs <= 4.1 Hz at 100 sps: linear vs band-limited interpolation differ by < 1 - sinc^2(0.041) = 0.6 %
  // at 4.1 Hz and far less where the oscillators respond; the zero pad leaves 1 % of the tail
  // (docs/spectra.md 0.4
  // %).
  std::printf("FFT vs NJ (band-limited record): worst SD rel diff %.3e\n", worst);
  CHECK(worst < 5e-3);
}

TEST_CASE("short-period modes: identical where ns = 1, close to each other below 10 dt, PSA -> PGA") {
  const auto ts = series(0.01, 3000, band_limited);
  sp::SpectrumOptions o;
  o.periods = {0.004, 0.02, 0.1, 1.0};
  o.dampings = {0.05};
  std::vector<std::vector<sp::SpectrumPoint>> r;
  for (auto m :
       {sp::ShortPeriodMode::None, sp::ShortPeriodMode::LinearSubstep, sp::ShortPeriodMode::FftResample}) {
    o.short_period = m;
    r.push_back(sp::response_spectrum(ts, o));
  }
  for (int k = 1; k < 3; ++k) {  // T = 0.1 and 1 s: ns = 1 in every mode
    CHECK(r[k][2].sd == r[0][2].sd);
    CHECK(r[k][3].sd == r[0][3].sd);
  }
  // Band-limited (<= 4.1 Hz) input: interpolation schemes agree closely; the rigid limit is the PGA
  // (tolerance 1 %: (f/f_osc)^2 < 1e-3 and the sub-sample peak of a 4 Hz wave is within 1 - cos(pi 0.04/ns)).
  for (int k = 0; k < 3; ++k) CHECK(r[k][0].psa == doctest::Approx(ts.peak_abs()).epsilon(1e-2));
  CHECK(r[2][1].psa == doctest::Approx(r[1][1].psa).epsilon(1e-2));
}

TEST_CASE("Boore ns rule and numpy percentile") {
  CHECK(sp::substeps_for(0.05, 0.005) == 1);  // T = 10 dt
  CHECK(sp::substeps_for(0.01, 0.005) == 5);
  CHECK(sp::substeps_for(0.01, 0.02) == 20);
  std::vector<double> v{4, 1, 3, 2};
  CHECK(sp::percentile_linear(v, 50) == 2.5);
  CHECK(sp::percentile_linear(v, 100) == 4);
  CHECK(sp::percentile_linear(v, 25) == 1.75);
}

TEST_CASE("period SPEC: comma list, start:stop:count, @file, and errors") {
  CHECK(sp::parse_periods("0.1,0.5, 2") == std::vector<double>{0.1, 0.5, 2});
  const auto r = sp::parse_periods("0.01:10:4");
  REQUIRE(r.size() == 4);
  CHECK(r[1] == doctest::Approx(0.1));
  CHECK(r[3] == doctest::Approx(10));
  const auto f = slosh::test::fresh_path("periods.txt");
  slosh::write_text_atomic(f, "# periods\n0.2\n0.4, 0.8\n");
  CHECK(sp::parse_periods("@" + f.string()) == std::vector<double>{0.2, 0.4, 0.8});
  slosh::write_text_atomic(f, "0.2\nx\n");
  try {
    sp::parse_periods("@" + f.string());
    FAIL("no error");
  } catch (const slosh::InputError& e) {
    CHECK(std::string(e.what()).find(f.string() + ":2") != std::string::npos);
  }
  std::filesystem::remove(f);
  CHECK_THROWS_AS(sp::parse_periods("1:0.1:5"), slosh::InputError);
  CHECK_THROWS_AS(sp::parse_periods("-1"), slosh::InputError);
  CHECK_THROWS_AS(sp::parse_dampings("1.5"), slosh::InputError);
  CHECK_THROWS_AS(sp::parse_short_period_mode("sinc"), slosh::InputError);
}

TEST_CASE("spectrum CSV: metadata lines then the contract header") {
  sp::SpectrumPoint p{
      0.05, 1.0, 0.1, 0.2, 3.0, 0.6, 3.9,
  };
  sp::SpectrumCsvMeta m{"x.AT2", "peer-at2", "g", "", "none", false, {}};
  const auto text = sp::spectrum_csv({p}, {}, m);
  CHECK(text.find("# record: x.AT2\n") != std::string::npos);
  CHECK(text.find("# damping: 0.05\n") != std::string::npos);
  CHECK(text.find("\ndamping,period_s,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,psa_g\n0.05,1,") !=
        std::string::npos);
  const auto t2 = sp::spectrum_csv({p}, {{0.05, 1.0, 9.81, 19.62}}, m);
  CHECK(t2.find("psa_g,rotd50_psa_g,rotd100_psa_g\n") != std::string::npos);
  CHECK(t2.find(",1,2\n") != std::string::npos);
}
