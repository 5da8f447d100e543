// Mechanical models (Housner 1963, ACI 350.3, EN 1998-4, API 650) against docs/analytic.md §3 tables and
// values.
#include <cmath>

#include <doctest/doctest.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/analytic/models.hpp"

using namespace slosh;
using namespace slosh::analytic;

namespace {
double round_to(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::round(v * s) / s;
}
}  // namespace

TEST_CASE(
    "docs/analytic.md §3.1 comparison table (rectangular, H/L 0.2-1.5): exact, Housner and ACI columns") {
  // Columns: H/L, m_i exact, Housner, m_c1 exact, "Housner", h_i exact, ACI, h'_i exact, ACI, h_c1 exact,
  // ACI.
  const double tab[6][11] = {
      {0.20, 0.2169, 0.2309, 0.7184, 0.7384, 0.401, 0.375, 2.108, 2.041, 0.516, 0.516},
      {0.33, 0.3524, 0.3771, 0.6072, 0.6232, 0.402, 0.375, 1.223, 1.201, 0.540, 0.541},
      {0.50, 0.5000, 0.5423, 0.4733, 0.4850, 0.405, 0.375, 0.809, 0.797, 0.583, 0.583},
      {0.67, 0.6062, 0.6652, 0.3738, 0.3828, 0.409, 0.375, 0.643, 0.627, 0.628, 0.629},
      {1.00, 0.7296, 0.8075, 0.2571, 0.2631, 0.419, 0.406, 0.524, 0.494, 0.708, 0.709},
      {1.50, 0.8191, 0.9019, 0.1720, 0.1760, 0.434, 0.438, 0.478, 0.450, 0.792, 0.793}};
  const Tank t = Tank::parse("box:L=1,B=1,H=10");
  for (const auto& row : tab) {
    const double H = row[0];  // L = 1 m, so H = H/L
    const auto ex = mechanical_model("exact", t, H, 8);
    const auto ho = mechanical_model("housner1963", t, H);
    const auto ac = mechanical_model("aci350_3", t, H);
    CHECK(round_to(ex.impulsive_mass_ratio, 4) == row[1]);
    CHECK(round_to(ho.impulsive_mass_ratio, 4) == row[2]);
    CHECK(round_to(ac.impulsive_mass_ratio, 4) == row[2]);  // same expression (0.866 = sqrt(3)/2)
    CHECK(round_to(ex.convective[0].mass_ratio, 4) == row[3]);
    // The table's "Housner" m_c1 column is ACI's 0.264 (L/H) tanh(3.16 H/L); Housner's own constants
    // sqrt(5/2)/3 / 2 = 0.26352 and sqrt(10) = 3.1623 give 0.12-0.18 % less, hence 0.2 % for housner1963.
    CHECK(round_to(ac.convective[0].mass_ratio, 4) == row[4]);
    CHECK(std::abs(ho.convective[0].mass_ratio / row[4] - 1.0) < 0.002);
    CHECK(round_to(ex.impulsive_height_ebp_ratio, 3) == row[5]);
    CHECK(round_to(ac.impulsive_height_ebp_ratio, 3) == row[6]);
    CHECK(round_to(ex.impulsive_height_ibp_ratio, 3) == row[7]);
    CHECK(round_to(ac.impulsive_height_ibp_ratio, 3) == row[8]);
    CHECK(round_to(ex.convective[0].height_ebp_ratio, 3) == row[9]);
    CHECK(round_to(ac.convective[0].height_ebp_ratio, 3) == row[10]);
    // Housner's convective height (sqrt(5/2) in place of 3.16) is "essentially exact": within 0.002.
    CHECK(std::abs(ho.convective[0].height_ebp_ratio - row[9]) < 0.002);
  }
}

TEST_CASE("Housner's masses add up to more than m (1.027 at H/L = 0.5, docs/analytic.md §3.1)") {
  const auto ho = mechanical_model("housner1963", Tank::parse("box:L=1,B=1,H=10"), 0.5);
  CHECK(round_to(ho.impulsive_mass_ratio + ho.convective[0].mass_ratio, 3) == 1.027);
}

TEST_CASE(
    "API 650 convective period: D = 40 m, H = 20 m gives 6.7482 s vs exact 6.78 s (docs/analytic.md §3.4)") {
  const Tank t = Tank::parse("cylinder:D=40,H=30");
  const auto api = mechanical_model("api650", t, 20.0);
  CHECK(round_to(api.convective[0].period, 4) == 6.7482);
  // docs/analytic.md quotes 6.7814 s exact (digitalmodel golden test). That value is for g = 9.80665; with
  // the study's g = 9.81 the exact period is 6.7814 * sqrt(9.80665/9.81) = 6.7802 s (T ~ g^-1/2).
  const double T1 = sloshing_modes(t, 20.0, 1)[0].period;
  CHECK(T1 == doctest::Approx(6.7814 * std::sqrt(9.80665 / 9.81)).epsilon(1e-4));
  CHECK(std::abs(api.convective[0].period / T1 - 1.0) < 0.01);  // "<1 %"
}

TEST_CASE("ACI 350.3 period formula is the first-mode exact period with pi -> 3.16") {
  // T_c = 2 pi sqrt(L / (3.16 g tanh(3.16 H/L))) vs exact 2 pi / sqrt(g (pi/L) tanh(pi H/L)): the
  // ratio k'/k = 3.16/pi = 1.00585 makes T_c shorter by between 0.29 % (deep, T ~ k^-1/2) and 0.585 %
  // (shallow, T ~ 1/k): bounded by 3.16/pi - 1.
  const Tank t = Tank::parse("box:L=3,B=3,H=6");
  for (double H : {0.6, 1.0, 2.0, 3.0, 4.5}) {
    const double ex = sloshing_modes(t, H, 1)[0].period,
                 ac = mechanical_model("aci350_3", t, H).convective[0].period;
    CHECK(ac < ex);
    CHECK(1.0 - ac / ex < 3.16 / kPi - 1.0);
  }
}

TEST_CASE("EN 1998-4 model: exact impulsive + first mode, API not applicable to boxes, names") {
  const Tank c = Tank::parse("cylinder:R=1.744,H=3"), b = Tank::parse("box:L=3,B=3,H=3");
  const auto en = mechanical_model("en1998_4", c, 2.0);
  const auto ex = mechanical_model("exact", c, 2.0, 8);
  CHECK(en.convective.size() == 1);
  CHECK(en.impulsive_mass_ratio == ex.impulsive_mass_ratio);
  CHECK(en.convective[0].mass_ratio == ex.convective[0].mass_ratio);
  CHECK(en.from_memory);
  CHECK_FALSE(mechanical_model("api650", b, 2.0).applicable);
  CHECK(mechanical_model("api650", c, 2.0).applicable);
  CHECK(all_models(c, 2.0).size() == model_names().size());
  CHECK_THROWS_AS(mechanical_model("housner", c, 2.0), InputError);
}
