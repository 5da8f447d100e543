// Natural modes, J1' zeros, and the exact mass / height series against docs/analytic.md §2 and docs/study.md
// §6 Table 2.
#include <cmath>

#include <doctest/doctest.h>
#include <gsl/gsl_sf_bessel.h>

#include "slosh/analytic/modal.hpp"

using namespace slosh;
using namespace slosh::analytic;

namespace {
double round_to(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::round(v * s) / s;
}
}  // namespace

TEST_CASE("J1' zeros: tabulated values and residual below 1e-12") {
  // Abramowitz & Stegun Table 9.5 (j'_{1,s}, 5 decimals). docs/analytic.md §2.3 lists the same first five to
  // 4 decimals; its values 6-8 (18.0160, 21.1660, 24.1484) do not match A&S (18.01553, 21.16437, 24.31133).
  const double as[] = {1.84118, 5.33144, 8.53632, 11.70600, 14.86359, 18.01553, 21.16437, 24.31133};
  const double doc[] = {1.8412, 5.3314, 8.5363, 11.7060, 14.8636};
  const auto z = j1prime_zeros(60);
  REQUIRE(z.size() == 60);
  for (int i = 0; i < 8; ++i) CHECK(std::abs(z[i] - as[i]) <= 5.000001e-6);  // half a unit of the 5th decimal
  for (int i = 0; i < 5; ++i) CHECK(round_to(z[i], 4) == doc[i]);
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double x = z[i];
    const double f = gsl_sf_bessel_J0(x) - gsl_sf_bessel_J1(x) / x;          // J1'(x)
    const double fp = -f / x - (1.0 - 1.0 / (x * x)) * gsl_sf_bessel_J1(x);  // J1''(x) (Bessel's equation)
    CHECK(std::abs(f / fp) < 1e-12);          // Newton step = distance to the true zero, to first order
    if (i > 0) CHECK(z[i] - z[i - 1] > 3.0);  // no zero skipped (spacing tends to pi)
  }
}

TEST_CASE("paper Table 2, circular: R = 1.744 m reproduces the printed periods") {
  const Tank t = Tank::parse("cylinder:R=1.744,H=3");
  const double fills[] = {1.0, 2.0, 2.55, 2.85},
               paper[] = {2.205, 1.981, 1.961, 1.957};  // docs/study.md §6 Table 2
  for (int i = 0; i < 4; ++i) {
    const double T1 = sloshing_modes(t, fills[i], 1)[0].period;
    MESSAGE("H = " << fills[i] << " m: T1 = " << T1 << " s, paper " << paper[i]);
    CHECK(round_to(T1, 3) == paper[i]);
  }
}

TEST_CASE("paper Table 2, rectangular: L = 3.0 m within 0.5 %") {
  // Not exact by design: no single L fits all four printed periods (docs/analytic.md §1); L = 3.0 m is
  // 0.3-0.5 % short at the deep fills. 0.5 % is the spread docs/analytic.md §1 documents.
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  const double fills[] = {1.0, 2.0, 2.55, 2.85}, paper[] = {2.218, 1.997, 1.978, 1.974};
  for (int i = 0; i < 4; ++i) {
    const double T1 = sloshing_modes(t, fills[i], 1)[0].period;
    MESSAGE("H = " << fills[i] << " m: T1 = " << T1 << " s, paper " << paper[i] << ", diff "
                   << 100.0 * (T1 / paper[i] - 1.0) << " %");
    CHECK(std::abs(T1 / paper[i] - 1.0) < 0.005);
  }
}

TEST_CASE("docs/analytic.md §2.3 table: circular R = 1.744 m, every exact column to the printed digits") {
  // Columns H, gamma, T1, m_c1/m, m_c2/m, m_i/m, h_c1/H, h'_c1/H, h_i/H, h'_i/H (header row lost in the doc).
  const double tab[4][10] = {{1.00, 0.573, 2.2050, 0.6215, 0.0238, 0.3438, 0.542, 1.292, 0.400, 1.253},
                             {2.00, 1.147, 1.9812, 0.3849, 0.0119, 0.5977, 0.629, 0.745, 0.407, 0.650},
                             {2.55, 1.462, 1.9614, 0.3080, 0.0094, 0.6783, 0.676, 0.726, 0.412, 0.562},
                             {2.85, 1.634, 1.9572, 0.2768, 0.0084, 0.7110, 0.699, 0.732, 0.416, 0.534}};
  const Tank t = Tank::parse("cylinder:R=1.744,H=3");
  for (const auto& row : tab) {
    const double H = row[0];
    const auto m = sloshing_modes(t, H, 2);
    const auto ip = impulsive_properties(t, H);
    CHECK(round_to(H / t.radius, 3) == row[1]);
    CHECK(round_to(m[0].period, 4) == row[2]);
    CHECK(round_to(m[0].mass_ratio, 4) == row[3]);
    CHECK(round_to(m[1].mass_ratio, 4) == row[4]);
    CHECK(round_to(ip.mass_ratio, 4) == row[5]);
    CHECK(round_to(m[0].height_ebp_ratio, 3) == row[6]);
    CHECK(round_to(m[0].height_ibp_ratio, 3) == row[7]);
    CHECK(round_to(ip.height_ebp_ratio, 3) == row[8]);
    CHECK(round_to(ip.height_ibp_ratio, 3) == row[9]);
  }
}

TEST_CASE(
    "docs/analytic.md §2 table (after §2.3): rectangular L = 3.0 m, every exact column to the printed "
    "digits") {
  // Columns H, T1, m_c1/m, m_i/m, h_c1/H, h'_c1/H, h_i/H, h'_i/H.
  const double tab[4][8] = {{1.00, 2.2186, 0.6043, 0.3557, 0.541, 1.306, 0.402, 1.210},
                            {2.00, 1.9903, 0.3755, 0.6045, 0.627, 0.747, 0.409, 0.645},
                            {2.55, 1.9698, 0.3006, 0.6836, 0.674, 0.726, 0.414, 0.560},
                            {2.85, 1.9654, 0.2702, 0.7157, 0.697, 0.731, 0.418, 0.534}};
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  for (const auto& row : tab) {
    const double H = row[0];
    const auto m = sloshing_modes(t, H, 1);
    const auto ip = impulsive_properties(t, H);
    CHECK(round_to(m[0].period, 4) == row[1]);
    CHECK(round_to(m[0].mass_ratio, 4) == row[2]);
    CHECK(round_to(ip.mass_ratio, 4) == row[3]);
    CHECK(round_to(m[0].height_ebp_ratio, 3) == row[4]);
    CHECK(round_to(m[0].height_ibp_ratio, 3) == row[5]);
    CHECK(round_to(ip.height_ebp_ratio, 3) == row[6]);
    CHECK(round_to(ip.height_ibp_ratio, 3) == row[7]);
  }
}

TEST_CASE("rectangular modes: all n listed, odd ones excited, w^2 = g k tanh(kH)") {
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  const auto all = natural_modes(t, 2.0, 6);
  REQUIRE(all.size() == 6);
  for (const auto& m : all) {
    CHECK(m.excited == (m.n % 2 == 1));
    CHECK((m.wall_coefficient > 0.0) == m.excited);
    const double k = m.n * kPi / 3.0;
    CHECK(m.omega * m.omega == doctest::Approx(kGravity * k * std::tanh(k * 2.0)).epsilon(1e-14));
  }
  const auto ex = sloshing_modes(t, 2.0, 3);
  CHECK(ex[0].n == 1);
  CHECK(ex[1].n == 3);
  CHECK(ex[2].n == 5);
  // Wall coefficients 8/(n^2 pi^2) of docs/analytic.md §2.2: 0.81057, 0.09006, 0.03242.
  CHECK(round_to(ex[0].wall_coefficient, 5) == 0.81057);
  CHECK(round_to(ex[1].wall_coefficient, 5) == 0.09006);
  CHECK(round_to(ex[2].wall_coefficient, 5) == 0.03242);
}

TEST_CASE("circular wall coefficients 2/(lambda^2-1) match docs/analytic.md §2.3") {
  const auto m = sloshing_modes(Tank::parse("cylinder:R=1.744,H=3"), 2.0, 6);
  const double doc[] = {0.83683, 0.07293, 0.02783, 0.01470, 0.00909, 0.00618};
  for (int i = 0; i < 6; ++i) CHECK(round_to(m[i].wall_coefficient, 5) == doc[i]);
}

TEST_CASE("mass sums m_i + sum m_cn = m: residual is the omitted convective tail") {
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    for (double H : {0.3, 1.0, 2.0, 2.85}) {
      const auto ip = impulsive_properties(t, H);
      const auto many = sloshing_modes(t, H, 2000);
      double s = ip.mass_ratio, tail = 0.0;
      for (std::size_t i = 0; i < many.size(); ++i) (i < 8 ? s : tail) += many[i].mass_ratio;
      // Beyond N = 2000 modes m_cn/m <= 8 L/(n^3 pi^3 H), n odd > 2N-1 (box), summing to < 8L/(pi^3 H)/(4
      // (2N-1)^2); or <= 2/(lambda^3 gamma), lambda > (n - 1/4) pi (cylinder), summing to < 2/(pi^3 gamma)/(2
      // (N-1)^2).
      const double N = 2000.0;
      const double bound = t.is_box()
                               ? 8.0 * t.length / (kPi * kPi * kPi * H) / (4.0 * (2 * N - 1) * (2 * N - 1))
                               : 2.0 * t.radius / (kPi * kPi * kPi * H) / (2.0 * (N - 1) * (N - 1));
      CHECK(1.0 - s - tail >= -1e-12);
      CHECK(1.0 - s - tail <= bound + 1e-12);
      // docs/analytic.md quotes 1e-4 (box) / 2e-4 (cylinder, 8 modes); with 8 modes the exact tail is 2.6e-4
      // to 8.3e-4 at the study's fills (it scales as 1/(N^2 gamma)), so 1e-4 needs more modes: 40 suffice
      // here.
      double s40 = ip.mass_ratio;
      for (int i = 0; i < 40; ++i) s40 += many[static_cast<std::size_t>(i)].mass_ratio;
      CHECK(std::abs(1.0 - s40) < (H < 0.5 ? 2e-4 : 1e-4));
      MESSAGE(std::string(spec) << " H=" << H << ": 8-mode residual " << 1.0 - s << ", 40-mode "
                                << 1.0 - s40);
    }
  }
}

TEST_CASE("quasi-static moment identities: sum m h = m H/2 (EBP), + m (L^2/12H or R^2/4H) (IBP)") {
  // Derived: a rigidly tilting liquid has a uniform dynamic wall pressure -rho a_g x and base pressure
  // -rho a_g x, whose moments are m a_g H/2 and rho a_g (B L^3/12 or pi R^4/4). Series truncation error of
  // 2000 convective modes < 1e-7 (tail bound as above times heights <= 2).
  for (const char* spec : {"box:L=3,B=2,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    for (double H : {0.5, 2.0, 2.85}) {
      const auto ip = impulsive_properties(t, H);
      double me = ip.mass_ratio * ip.height_ebp_ratio, mi = ip.mass_ratio * ip.height_ibp_ratio;
      for (const auto& m : sloshing_modes(t, H, 2000)) {
        me += m.mass_ratio * m.height_ebp_ratio;
        mi += m.mass_ratio * m.height_ibp_ratio;
      }
      const double extra =
          t.is_box() ? t.length * t.length / (12.0 * H * H) : t.radius * t.radius / (4.0 * H * H);
      CHECK(std::abs(me - 0.5) < 1e-7);
      CHECK(std::abs(mi - 0.5 - extra) < 1e-7);
    }
  }
}

TEST_CASE("wall coefficients sum to 1: remainder ~ 2/(pi^2 N)") {
  // Box: 1 - sum_{odd n <= 2N-1} 8/(n^2 pi^2) = (8/pi^2) sum_{odd n > 2N-1} n^-2 ~ 2/(pi^2 N);
  // cylinder: lambda_n ~ (n + 1/4) pi, so the remainder ~ 2/(pi^2 N) as well. At N = 2000 the O(1/N^2)
  // correction is < 0.1 % of the remainder: checked within 1 %.
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const auto m = sloshing_modes(Tank::parse(spec), 2.0, 2000);
    double s = 0.0, prev = 1.0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      s += m[i].wall_coefficient;
      CHECK(1.0 - s < prev);  // monotone
      prev = 1.0 - s;
    }
    CHECK((1.0 - s) * 2000.0 == doctest::Approx(2.0 / (kPi * kPi)).epsilon(0.01));
  }
}

TEST_CASE("impulsive series: converged in the number of terms (tail correction)") {
  // The 1500-term series with its integral tail must agree with a 40000-term brute-force sum of the
  // box mass series (tail beyond 40000 terms < 1/(2 pi nu^2) ~ 1e-11).
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  const double H = 2.0;
  double s = 0.0;
  for (int m = 0; m < 40000; ++m) {
    const double nu = (2 * m + 1) * kPi / 2.0;
    s += std::tanh(nu * 1.5 / H) / (nu * nu * nu);
  }
  CHECK(impulsive_properties(t, H).mass_ratio == doctest::Approx(4.0 * H / 3.0 * s).epsilon(1e-10));
  // Cylinder: m_i/m = 2 gamma sum I1(x)/(nu^3 I1'(x)), x = nu/gamma; 40000 terms leave < 2 gamma/(2 pi nu^2)
  // ~ 2e-11 relative.
  const Tank c = Tank::parse("cylinder:R=1.744,H=3");
  const double g = H / 1.744;
  double sc = 0.0;
  for (int m = 0; m < 40000; ++m) {
    const double nu = (2 * m + 1) * kPi / 2.0, x = nu / g;
    const double i1 = gsl_sf_bessel_I1_scaled(x), i1p = gsl_sf_bessel_I0_scaled(x) - i1 / x;
    sc += i1 / (i1p * nu * nu * nu);
  }
  CHECK(impulsive_properties(c, H).mass_ratio == doctest::Approx(2.0 * g * sc).epsilon(1e-9));
}

TEST_CASE("bad requests are InputError") {
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  CHECK_THROWS_AS(sloshing_modes(t, 3.0, 8), InputError);   // fill at the roof
  CHECK_THROWS_AS(sloshing_modes(t, -1.0, 8), InputError);  // negative fill
  CHECK_THROWS_AS(sloshing_modes(t, 2.0, 0), InputError);   // no modes
  CHECK_THROWS_AS(impulsive_properties(t, 3.5), InputError);
}
