// Verification cases of the analytic model: the paper's Table 2 periods, the closed-form harmonic response of
// docs/analytic.md §2.1, mass and wall-coefficient sums and the quasi-static limit. Expected values are
// computed here from the formulas (own mode frequencies, own J1' zeros with std::cyl_bessel_j), not by
// analytic/.
#include <cmath>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/analytic/modal.hpp"
#include "slosh/common/tank.hpp"
#include "slosh/common/units.hpp"

namespace slosh::pipeline::verify {
namespace {

namespace an = slosh::analytic;

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y,
                    std::string style = "lines") {
  return plot::Series{std::move(label), std::move(x), std::move(y), std::move(style)};
}

const Tank kBox = Tank::parse("box:L=3,B=3,H=3");
const Tank kCyl = Tank::parse("cylinder:R=1.744,H=3");

// docs/study.md §6 Table 2 and docs/analytic.md §1 (fills 33/67/85/95 % of 3 m).
constexpr double kFills[4] = {1.00, 2.00, 2.55, 2.85};
constexpr double kPaperRect[4] = {2.218, 1.997, 1.978, 1.974};
constexpr double kPaperCirc[4] = {2.205, 1.981, 1.961, 1.957};
constexpr double kDerivedRect[4] = {2.2186, 1.9903, 1.9698, 1.9654};
constexpr double kDerivedCirc[4] = {2.2050, 1.9812, 1.9614, 1.9572};

CaseOutput run_table2(const CaseEnv&) {
  CaseOutput out;
  std::vector<double> f, rect, circ;
  for (int i = 0; i < 4; ++i) {
    const double tr = an::sloshing_modes(kBox, kFills[i], 1)[0].period;
    const double tc = an::sloshing_modes(kCyl, kFills[i], 1)[0].period;
    const int pct = static_cast<int>(std::lround(100 * kFills[i] / 3.0));
    // Circular: to the printed digits (half a unit of the 3rd decimal), docs/analytic.md §1 with R = 1.744 m.
    out.rows.push_back(
        abs_row(fmt::format("circular R = 1.744 m, fill {} m ({} %): T1", kFills[i], pct), tc, kPaperCirc[i],
                5e-4, "s", "docs/study.md §6 Table 2 (to the printed digits, R from docs/analytic.md §1)"));
    // Rectangular: no single L fits (docs/analytic.md §1): L = 3.0 m within 0.5 %.
    Row r =
        rel_row(fmt::format("rectangular L = 3.0 m, fill {} m ({} %): T1", kFills[i], pct), tr, kPaperRect[i],
                5e-3, "s", "docs/study.md §6 Table 2 (rtol 0.5 %: no single L fits, docs/analytic.md §1)");
    r.note =
        "the paper's L is unknown; docs/analytic.md §1 finds L = 3.0 m 0.3-0.5 % short at the deep fills";
    out.rows.push_back(r);
    out.rows.push_back(
        abs_row(fmt::format("rectangular fill {} m: T1 vs docs/analytic.md §1 value", kFills[i]), tr,
                kDerivedRect[i], 5e-5, "s", "docs/analytic.md §1 (4 printed decimals)"));
    out.rows.push_back(abs_row(fmt::format("circular fill {} m: T1 vs docs/analytic.md §1 value", kFills[i]),
                               tc, kDerivedCirc[i], 5e-5, "s", "docs/analytic.md §1 (4 printed decimals)"));
    f.push_back(kFills[i]), rect.push_back(tr), circ.push_back(tc);
  }
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title = "Table 2: fundamental sloshing period";
  p.xlabel = "fill depth (m)", p.ylabel = "T1 (s)";
  std::vector<double> fx(std::begin(kFills), std::end(kFills));
  p.series = {series("rectangular L = 3 m (slosh)", f, rect, "linespoints"),
              series("rectangular (paper)", fx, {std::begin(kPaperRect), std::end(kPaperRect)}, "points"),
              series("circular R = 1.744 m (slosh)", f, circ, "linespoints"),
              series("circular (paper)", fx, {std::begin(kPaperCirc), std::end(kPaperCirc)}, "points")};
  return out;
}

/// Closed-form undamped wall elevation at x = +half extent for a_g = a0 sin(W t) from rest (docs/analytic.md
/// §2.1, §4 recipe 2), `modes` excited modes, at times t.
std::vector<double> closed_form_eta(const Tank& tank, double H, double a0, double W, int modes,
                                    const std::vector<double>& t) {
  std::vector<double> eta(t.size(), 0.0);
  for (int j = 0; j < modes; ++j) {
    double k, coef;
    if (tank.is_box()) {
      const int n = 2 * j + 1;
      k = n * kPi / tank.length;
      coef = 0.5 * tank.length * 8.0 / (n * n * kPi * kPi);
    } else {
      const double lam = j1p_zero(j + 1);
      k = lam / tank.radius;
      coef = tank.radius * 2.0 / (lam * lam - 1.0);
    }
    const double w = std::sqrt(kGravity * k * std::tanh(k * H));
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double D = std::abs(W - w) < 1e-12
                           ? -a0 / (2 * w * w) * (std::sin(w * t[i]) - w * t[i] * std::cos(w * t[i]))
                           : -a0 / (w * w - W * W) * (std::sin(W * t[i]) - W / w * std::sin(w * t[i]));
      eta[i] += coef * w * w * D / kGravity;
    }
  }
  return eta;
}

// Modal time history (NJ, zeta = 0, 8 modes) against the closed form, off resonance (W = 0.7 w1) and at
// resonance. NJ is exact for piecewise-linear input; the only error is the linear interpolation of the sine
// between samples, relative (W dt)^2/8 < 3e-5 at dt = 5 ms: tolerance 1e-3 of the peak.
CaseOutput run_harmonic(const CaseEnv&) {
  CaseOutput out;
  const double H = 2.0, a0 = 0.1, dt = 0.005, dur = 20.0;
  auto& fig = out.figure.emplace();
  fig.title = "Modal time history against the closed form (docs/analytic.md §2.1), a0 = 0.1 m/s2, zeta = 0";
  for (const Tank* tank : {&kBox, &kCyl}) {
    const double w1 = an::sloshing_modes(*tank, H, 1)[0].omega;
    for (double ratio : {0.7, 1.0}) {
      const double W = ratio * w1;
      TimeSeries ag;
      ag.dt = dt;
      std::vector<double> t;
      for (std::size_t i = 0; i * dt <= dur + 1e-9; ++i) {
        t.push_back(i * dt);
        ag.values.push_back(a0 * std::sin(W * t.back()));
      }
      an::ModalOptions mo;
      mo.modes = 8;
      mo.damping = 0.0;
      const auto mine = an::wall_elevation(*tank, H, ag, mo, tank->half_extent_x(), 0.0);
      const auto ref = closed_form_eta(*tank, H, a0, std::abs(ratio - 1.0) < 1e-12 ? w1 : W, 8, t);
      double err = 0;
      for (std::size_t i = 0; i < t.size(); ++i) err = std::max(err, std::abs(mine[i] - ref[i]));
      const std::string name = fmt::format("{} H = 2 m, W = {} w1",
                                           tank->is_box() ? "box L = 3 m" : "cylinder R = 1.744 m", ratio);
      Row r = max_row(name + ": max |eta - closed form| / max |eta|, 20 s", err / max_abs(ref), 1e-3, "",
                      "docs/analytic.md §2.1 closed form (undamped, from rest); bound (W dt)^2/8 = 3e-5");
      r.note = fmt::format("peak eta {:.4f} m", max_abs(ref));
      out.rows.push_back(r);
      if (ratio == 0.7) {
        auto& p = fig.panels.emplace_back();
        p.title = name;
        p.xlabel = "t (s)", p.ylabel = "eta at +x wall (m)";
        p.series = {series("slosh analytic", t, mine), series("closed form", t, ref)};
      }
    }
  }
  out.settings = {{"depth_m", H}, {"a0_m_s2", a0}, {"dt_s", dt}, {"modes", 8}, {"damping", 0.0}};
  return out;
}

// Sums: m_i + sum m_cn = m (docs/analytic.md §2.2 "verified numerically to 1e-4"); wall coefficients sum to 1
// (the Fourier / Dini series of x, tail bound ~ 4/(pi^2 (2N-1)) for N = 2000 modes: 1e-4, tolerance 2e-4);
// the quasi-static limit eta(+x wall) = -(L/2) a_g/g (modal.hpp sign: the liquid tilts against a_g).
CaseOutput run_sums(const CaseEnv&) {
  CaseOutput out;
  auto& fig = out.figure.emplace();
  fig.title = "Partial sums of the mass and wall-coefficient series, H = 2 m";
  auto& p = fig.panels.emplace_back();
  p.xlabel = "modes N", p.ylabel = "1 - partial sum", p.logx = p.logy = true;
  for (const Tank* tank : {&kBox, &kCyl}) {
    const std::string name = tank->is_box() ? "box L = 3 m" : "cylinder R = 1.744 m";
    for (double H : {1.0, 2.0, 2.85}) {
      const auto modes = an::sloshing_modes(*tank, H, 50);
      double m = an::impulsive_properties(*tank, H).mass_ratio;
      for (const auto& md : modes) m += md.mass_ratio;
      out.rows.push_back(abs_row(fmt::format("{}, H = {} m: m_i/m + sum of 50 m_cn/m", name, H), m, 1.0, 1e-4,
                                 "", "docs/analytic.md §2.2/§2.3 mass sum (verified there to 1e-4)"));
    }
    const auto many = an::sloshing_modes(*tank, 2.0, 2000);
    double s = 0;
    std::vector<double> n, rem;
    for (std::size_t i = 0; i < many.size(); ++i) {
      s += many[i].wall_coefficient;
      if (i + 1 == 1 || i + 1 == 3 || i + 1 == 10 || i + 1 == 30 || i + 1 == 100 || i + 1 == 300 ||
          i + 1 == 1000 || i + 1 == 2000)
        n.push_back(static_cast<double>(i + 1)), rem.push_back(1 - s);
    }
    out.rows.push_back(abs_row(name + ": sum of 2000 wall coefficients", s, 1.0, 2e-4, "",
                               "docs/analytic.md §2.2/§2.3 (series of x sums to 1); tail bound 1e-4"));
    p.series.push_back(series(name + " wall coefficients", n, rem, "linespoints"));
    // Quasi-static: a_g ramps to 0.1 m/s^2 over 5 s and holds; zeta = 0.9 damps the modes out by t = 60 s.
    TimeSeries ag;
    ag.dt = 0.01;
    for (int i = 0; i <= 6000; ++i) ag.values.push_back(0.1 * std::min(1.0, i * 0.01 / 5.0));
    an::ModalOptions mo;
    mo.modes = 200;
    mo.damping = 0.9;
    const double eta = an::wall_elevation(*tank, 2.0, ag, mo, tank->half_extent_x(), 0.0).back();
    const double expect = -tank->half_extent_x() * 0.1 / kGravity;
    out.rows.push_back(
        rel_row(name + ": quasi-static eta(+x wall), a_g = 0.1 m/s2 held", eta, expect, 2e-3, "m",
                "docs/analytic.md §2.2 limit eta = -x a_g/g (200 modes: tail < 1e-3, tol 2e-3)"));
  }
  return out;
}

Case make(std::string id, std::string title, CaseOutput (*fn)(const CaseEnv&)) {
  Case c;
  c.id = std::move(id);
  c.group = "analytic";
  c.title = std::move(title);
  c.run = fn;
  return c;
}

}  // namespace

std::vector<Case> analytic_cases(Level) {
  return {
      make("analytic.table2", "Fundamental sloshing periods against the paper's Table 2", run_table2),
      make("analytic.harmonic", "Modal time history against the closed-form harmonic response", run_harmonic),
      make("analytic.sums", "Mass and wall-coefficient sums, quasi-static limit", run_sums),
  };
}

}  // namespace slosh::pipeline::verify
