// Spectral sources, design sloshing heights, SRSS forces and the roof-uplift estimate (docs/analytic.md §7).
#include <cmath>
#include <filesystem>
#include <fstream>

#include <doctest/doctest.h>
#include <gsl/gsl_sf_bessel.h>
#include <unistd.h>

#include "slosh/analytic/design.hpp"
#include "slosh/analytic/modal.hpp"
#include "temp_files.hpp"

using namespace slosh;
using namespace slosh::analytic;

namespace {
// A power-law table PSA = 3 T^-0.7: log-log interpolation is exact for it.
SpectralSource power_law(double damping) {
  std::vector<double> T, A;
  for (double t = 0.05; t < 10.0; t *= 1.3) {
    T.push_back(t);
    A.push_back(3.0 * std::pow(t, -0.7));
  }
  return SpectralSource::from_table(T, A, damping, "test table");
}
}  // namespace

TEST_CASE("roof uplift Φ(f/d) for the cylinder matches docs/analytic.md §7 (0.812, 0.466, 0.213, 0.056)") {
  // The doc prints 3 decimals from an unstated quadrature; ours gives 0.8122, 0.4658, 0.2127, 0.05546, so
  // the last value is 0.00054 below the printed 0.056: checked against the doc within 1e-3, and tightly
  // against an independent 2-D midpoint quadrature of (cos(theta) J1(l1 xi)/J1(l1) - f/d)+ xi (error ~1e-5).
  const double s[] = {0.0, 0.25, 0.5, 0.75}, doc[] = {0.812, 0.466, 0.213, 0.056};
  const double l1 = 1.8411837813406593;
  for (int i = 0; i < 4; ++i) {
    const double phi = cylinder_roof_phi(s[i]);
    CHECK(std::abs(phi - doc[i]) <= 1e-3);
    double q = 0.0;
    const int nr = 400, nt = 800;
    for (int a = 0; a < nr; ++a) {
      const double xi = (a + 0.5) / nr, amp = gsl_sf_bessel_J1(l1 * xi) / gsl_sf_bessel_J1(l1);
      for (int b = 0; b < nt; ++b) {
        const double th = 2.0 * kPi * (b + 0.5) / nt;
        const double eta = std::cos(th) * amp;
        q += std::max(0.0, eta - s[i]) * xi * (1.0 / nr) * (2.0 * kPi / nt);
      }
    }
    CHECK(std::abs(phi - q) < 1e-4);
    MESSAGE("Phi(" << s[i] << ") = " << phi << " (2-D midpoint " << q << ", docs/analytic.md " << doc[i]
                   << ")");
  }
  CHECK(cylinder_roof_phi(1.0) == 0.0);
}

TEST_CASE("rectangular roof uplift: closed form of §7 vs direct quadrature") {
  // F = rho g B int (d sin(pi x/L) - f)+ dx; midpoint rule with 2e5 cells: error < 1e-8 relative.
  const Tank t = Tank::parse("box:L=3,B=2,H=3");
  const double d = 0.4, f = 0.15;
  double q = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = -1.5 + 3.0 * (i + 0.5) / n;
    q += std::max(0.0, d * std::sin(kPi * x / 3.0) - f) * 3.0 / n;
  }
  CHECK(roof_uplift_force(t, d, f) == doctest::Approx(1000.0 * kGravity * 2.0 * q).epsilon(1e-7));
  CHECK(roof_uplift_force(t, 0.1, f) == 0.0);  // below the roof
}

TEST_CASE("spectral table: exact for power laws, errors outside the range") {
  const auto sp = power_law(0.005);
  for (double T : {0.07, 0.5, 1.9812, 7.0})
    CHECK(sp.psa(T) == doctest::Approx(3.0 * std::pow(T, -0.7)).epsilon(1e-12));
  CHECK_THROWS_AS(sp.psa(0.01), InputError);
  CHECK_THROWS_AS(sp.psa(20.0), InputError);
}

TEST_CASE("spectral source from a record: step input gives PSA = 2 a0 (undamped)") {
  // a_g = a0 after a one-sample ramp: undamped peak |u| = (a0/w^2)(1 + sin(w dt/2)/(w dt/2)), i.e. 2 a0/w^2
  // less (w dt)^2/48 relative (2.1e-5 for T = 2 s, dt = 0.01 s); sampling the peak misses it by at most
  // dt/2, another (w dt)^2/16 (6.2e-5). Tolerance 1e-4 covers both.
  TimeSeries ag;
  ag.dt = 0.01;
  ag.values.assign(2001, 0.5);
  ag.values[0] = 0.0;
  const auto sp = SpectralSource::from_record(ag, 0.0, "step");
  CHECK(sp.psa(2.0) == doctest::Approx(1.0).epsilon(1e-4));
  CHECK(sp.pga() == 0.5);
}

TEST_CASE("spectrum CSV: reads the rows of one damping, names the file on errors") {
  const auto dir = slosh::test::fresh_path("an");
  std::filesystem::create_directories(dir);
  const auto good = dir / "s.csv", bad = dir / "b.csv";
  {
    std::ofstream o(good);
    o << "# record: x\n# units: SI\ndamping,period_s,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,psa_g\n";
    for (double z : {0.005, 0.05})
      for (double T : {0.1, 1.0, 2.0, 4.0})
        o << z << "," << T << ",0,0,0,0," << (z < 0.01 ? 2.0 : 1.0) * T << ",0\n";
    std::ofstream b(bad);
    b << "damping,period_s,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,psa_g\n0.005,1.0,0,0,0,0,abc,0\n";
  }
  const auto sp = SpectralSource::from_csv(good, 0.005);
  CHECK(sp.psa(1.0) == doctest::Approx(2.0));
  CHECK(sp.psa(std::sqrt(2.0)) ==
        doctest::Approx(2.0 * std::sqrt(2.0)).epsilon(1e-12));  // log-log: linear law
  CHECK(SpectralSource::from_csv(good, 0.05).psa(2.0) == doctest::Approx(2.0));
  CHECK_THROWS_WITH_AS(SpectralSource::from_csv(good, 0.02), doctest::Contains("no rows at damping 0.02"),
                       InputError);
  CHECK_THROWS_WITH_AS(SpectralSource::from_csv(bad, 0.005), doctest::Contains("b.csv:2"), InputError);
  std::filesystem::remove_all(dir);
}

TEST_CASE("design values: first-mode coefficients 0.405 L and 0.837 R, SRSS >= first mode, freeboard") {
  const auto sp = power_law(0.005);
  DesignOptions opt;
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    const auto r = design_values(t, 2.85, sp, opt);
    CHECK(r.freeboard == doctest::Approx(0.15));
    const auto modes = sloshing_modes(t, 2.85, 1);
    const double sa = 3.0 * std::pow(modes[0].period, -0.7);
    double srss = 0.0, mode1 = 0.0;
    for (const auto& h : r.heights) {
      if (h.method == "exact_srss") srss = h.height;
      if (h.method == "exact_mode1") mode1 = h.height;
      if (h.method == "en1998_4" && h.applicable)
        CHECK(h.height == doctest::Approx(0.84 * t.radius * sa / kGravity));
      if (h.applicable && h.height > r.freeboard) {
        CHECK(h.roof_uplift > 0.0);
        CHECK(h.equivalent_head == doctest::Approx(h.height - 0.15));
      }
    }
    // 0.405 L (box) and 0.837 R (cylinder): docs/analytic.md §2.2 / §2.3 first-mode peak coefficients.
    CHECK(mode1 ==
          doctest::Approx((t.is_box() ? 0.4053 * 3.0 : 0.83683 * 1.744) * sa / kGravity).epsilon(2e-4));
    CHECK(srss >= mode1);
    CHECK(srss < mode1 * 1.05);  // higher modes add < 5 % in SRSS for this smooth spectrum
    REQUIRE_FALSE(r.forces.empty());
    const auto& fx = r.forces.front();
    CHECK(fx.model == "exact");
    CHECK(fx.base_shear == doctest::Approx(std::hypot(fx.impulsive_shear, fx.convective_shear)));
  }
}
