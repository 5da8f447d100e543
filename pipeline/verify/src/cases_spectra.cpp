// Verification cases of the response spectra: the published fixtures of docs/spectra.md (F1 PEER NGA-West2,
// F2 Boore TSPP, F5 Chopra) at their tolerances, closed forms, and the FFT cross-check at 0.5 %.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/common/io.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/record.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/synth.hpp"

namespace slosh::pipeline::verify {
namespace {

namespace sp = slosh::spectra;

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& p) {
  std::vector<std::vector<std::string>> rows;
  bool header = false;
  for (const auto& l : read_lines(p)) {
    if (l.empty() || l[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(l);
    std::string item;
    while (std::getline(ss, item, ',')) f.push_back(item);
    if (l.back() == ',') f.emplace_back();
    rows.push_back(f);
  }
  return rows;
}

/// The row of the worst relative error over all periods (measured vs published at that period).
Row worst_rel(const std::string& what, const std::vector<double>& periods, const std::vector<double>& mine,
              const std::vector<double>& ref, double rtol, const std::string& units,
              const std::string& source) {
  std::size_t w = 0;
  double worst = -1;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double e = std::abs(mine[i] - ref[i]) / std::abs(ref[i]);
    if (e > worst) worst = e, w = i;
  }
  Row r = rel_row(fmt::format("{}, worst of {} periods (T = {} s)", what, ref.size(), periods[w]), mine[w],
                  ref[w], rtol, units, source);
  r.note = fmt::format("worst relative error {:.3e}", worst);
  return r;
}

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y,
                    std::string style = "lines") {
  return plot::Series{std::move(label), std::move(x), std::move(y), std::move(style)};
}

// F1: PEER NGA-West2 web tool spectra of RSN8883/RSN8884 (pyrotd's test data). rtol 2e-4: docs/spectra.md
// table F1 (the tool prints 5 significant digits; NJ + linear sub-steps is PEER's own algorithm).
CaseOutput run_f1(const CaseEnv& env) {
  const std::string src = "PEER NGA-West2 via pyrotd fixture F1 (docs/spectra.md table; rtol 2e-4)";
  const std::map<std::string, std::pair<std::string, std::string>> files = {
      {"8883", {"RSN8883_14383980_13849360.AT2", "RSN8883_14383980_13849090.AT2"}},
      {"8884", {"RSN8884_14383980_13873360.AT2", "RSN8884_14383980_13873090.AT2"}}};
  struct Ref {
    std::vector<double> t, h1, h2, rotd;
  };
  std::map<std::string, std::map<double, Ref>> ref;
  for (const auto& r :
       csv_rows(env.shared("spectra-reference/derived/peer_nga_west2_RSN8883_RSN8884_psa.csv"))) {
    auto& x = ref[r[0]][std::stod(r[1])];
    x.t.push_back(std::stod(r[2]));
    x.h1.push_back(r[3].empty() ? kNaN : std::stod(r[3]));
    x.h2.push_back(r[4].empty() ? kNaN : std::stod(r[4]));
    x.rotd.push_back(std::stod(r[5]));
  }
  CaseOutput out;
  auto& panel = out.figure.emplace().panels.emplace_back();
  out.figure->title = "F1: PSA (g) against PEER NGA-West2, 5 % damping";
  panel.xlabel = "period (s)", panel.ylabel = "PSA (g)", panel.logx = panel.logy = true;
  for (const auto& [rsn, by_damping] : ref) {
    const auto r1 = sp::read_record(env.shared("spectra-reference/pyrotd/" + files.at(rsn).first));
    const auto r2 = sp::read_record(env.shared("spectra-reference/pyrotd/" + files.at(rsn).second));
    for (const auto& [zeta, x] : by_damping) {
      sp::SpectrumOptions o;
      o.periods = x.t;
      o.dampings = {zeta};
      std::vector<double> rotd;
      for (const auto& p : sp::rotd_spectrum(r1.accel, r2.accel, o)) rotd.push_back(p.rotd50_psa / kGravity);
      out.rows.push_back(worst_rel(fmt::format("RSN{} RotD50 PSA {} %", rsn, 100 * zeta), x.t, rotd, x.rotd,
                                   2e-4, "g", src));
      if (zeta != 0.05) continue;
      std::vector<double> h1, h2;
      for (const auto& p : sp::response_spectrum(r1.accel, o)) h1.push_back(p.psa / kGravity);
      for (const auto& p : sp::response_spectrum(r2.accel, o)) h2.push_back(p.psa / kGravity);
      out.rows.push_back(worst_rel(fmt::format("RSN{} H1 PSA 5 %", rsn), x.t, h1, x.h1, 2e-4, "g", src));
      out.rows.push_back(worst_rel(fmt::format("RSN{} H2 PSA 5 %", rsn), x.t, h2, x.h2, 2e-4, "g", src));
      panel.series.push_back(series("RSN" + rsn + " H1 slosh", x.t, h1));
      panel.series.push_back(series("RSN" + rsn + " H1 PEER", x.t, x.h1, "points"));
    }
  }
  out.settings = {{"method", "nj"}, {"short_period", "linear-substep"}, {"periods", 111}};
  return out;
}

/// smc2psa prints periods to 4 decimals; several are 1/f for a whole f in Hz (0.0667 = 1/15). Where the
/// printed value is 1/f rounded to 4 decimals use 1/f: the rounding (7.5e-4 relative at 0.0667 s) moves PSA
/// by up to 1.7e-3 on this record (same rule as tests/spectra/test_fixtures.cpp).
double boore_period(const std::string& printed) {
  const double t = std::stod(printed);
  const double f = std::round(1.0 / t);
  return std::abs(std::round(1e4 / f) / 1e4 - t) < 1e-12 ? 1.0 / f : t;
}

// F2: Boore's TSPP smc2psa_rot_gmrot on the A-CAT SMC pair, no short-period interpolation. rtol 1e-3:
// docs/spectra.md table F2 (7 printed digits; the remainder is the single-precision Fortran).
CaseOutput run_f2(const CaseEnv& env) {
  const std::string src = "Boore TSPP smc2psa via pyrotd fixture F2 (docs/spectra.md table; rtol 1e-3)";
  const auto r1 = sp::read_record(env.shared("spectra-reference/pyrotd/A-CAT090.AT2.smc"));
  const auto r2 = sp::read_record(env.shared("spectra-reference/pyrotd/A-CAT180.AT2.smc"));
  const auto rows = csv_rows(env.shared("spectra-reference/derived/smc2psa_A-CAT090_A-CAT180_damp0.05.csv"));
  sp::SpectrumOptions o;
  std::vector<double> ref[5];  // aa_1, aa_2, psa_1, psa_2, rotd50 (cm/s^2)
  const int col[5] = {2, 3, 4, 5, 10};
  for (const auto& r : rows) {
    o.periods.push_back(boore_period(r[0]));
    for (int k = 0; k < 5; ++k) ref[k].push_back(std::stod(r[col[k]]));
  }
  o.dampings = {0.05};
  o.short_period = sp::ShortPeriodMode::None;
  const auto s1 = sp::response_spectrum(r1.accel, o), s2 = sp::response_spectrum(r2.accel, o);
  const auto rd = sp::rotd_spectrum(r1.accel, r2.accel, o);
  std::vector<double> mine[5];
  for (std::size_t i = 0; i < s1.size(); ++i) {
    mine[0].push_back(100 * s1[i].sa), mine[1].push_back(100 * s2[i].sa);
    mine[2].push_back(100 * s1[i].psa), mine[3].push_back(100 * s2[i].psa);
    mine[4].push_back(100 * rd[i].rotd50_psa);
  }
  const char* names[5] = {"A-CAT090 SA 5 %", "A-CAT180 SA 5 %", "A-CAT090 PSA 5 %", "A-CAT180 PSA 5 %",
                          "A-CAT RotD50 PSA 5 %"};
  CaseOutput out;
  for (int k = 0; k < 5; ++k)
    out.rows.push_back(worst_rel(names[k], o.periods, mine[k], ref[k], 1e-3, "cm/s2", src));
  auto& fig = out.figure.emplace();
  fig.title = "F2: A-CAT090 PSA against Boore smc2psa, 5 % damping";
  auto& p = fig.panels.emplace_back();
  p.xlabel = "period (s)", p.ylabel = "PSA (cm/s2)", p.logx = p.logy = true;
  p.series = {series("slosh", o.periods, mine[2]), series("smc2psa", o.periods, ref[2], "points"),
              series("slosh RotD50", o.periods, mine[4]),
              series("smc2psa RotD50", o.periods, ref[4], "points")};
  out.settings = {{"method", "nj"}, {"short_period", "none"}, {"periods", o.periods.size()}};
  return out;
}

// F5: Chopra, Dynamics of Structures §6.4: peak deformation of El Centro N-S; published to 0.01 in,
// tolerance 0.02 in (docs/spectra.md table F5), g = 386 in/s^2.
CaseOutput run_f5(const CaseEnv& env) {
  const auto rec = sp::read_record(env.shared("records/elcentro_1940_NS_1559pts.AT2"));
  CaseOutput out;
  std::vector<double> tn, mine, pub;
  for (const auto& r : csv_rows(env.shared("spectra-reference/derived/chopra_elcentro_published_D.csv"))) {
    sp::SpectrumOptions o;
    o.periods = {std::stod(r[0])};
    o.dampings = {std::stod(r[1])};
    const double d_in = sp::response_spectrum(rec.accel, o)[0].sd / kGravity * 386.0;
    out.rows.push_back(
        abs_row(fmt::format("El Centro N-S peak deformation, Tn = {} s, zeta = {}", r[0], r[1]), d_in,
                std::stod(r[2]), 0.02, "in",
                "Chopra, Dynamics of Structures §6.4 " + r[3] + " (fixture F5; tol 0.02 in)"));
    tn.push_back(out.rows.size()), mine.push_back(d_in), pub.push_back(std::stod(r[2]));
  }
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title = "F5: El Centro peak deformation against Chopra §6.4";
  p.xlabel = "row", p.ylabel = "D (in)";
  p.series = {series("slosh", tn, mine, "linespoints"), series("Chopra", tn, pub, "points")};
  return out;
}

TimeSeries harmonic(double a0, double omega, double dt, double duration) {
  TimeSeries ts;
  ts.dt = dt;
  const auto n = static_cast<std::size_t>(duration / dt) + 1;
  for (std::size_t i = 0; i < n; ++i) ts.values.push_back(a0 * std::sin(omega * dt * static_cast<double>(i)));
  return ts;
}

// Closed forms of the SDOF (docs/spectra.md §1.1; Chopra §3.2, §4.3): resonance amplitude 1/(2 zeta) at the
// study's 0.5 %, step load 2/w^2, PSA(T -> 0) -> PGA.
CaseOutput run_closed_forms(const CaseEnv&) {
  CaseOutput out;
  const double zeta = 0.005, T = 2.0, w = 2 * kPi / T, dt = 0.01;
  // 1000 s: the transient has decayed to exp(-zeta w t) = 1.5e-7; sampling the peak and the piecewise-linear
  // input each change the amplitude by < (w dt)^2 / 8 = 1.2e-4: tolerance 1e-3.
  {
    sp::SpectrumOptions o;
    o.periods = {T};
    o.dampings = {zeta};
    const auto s = sp::response_spectrum(harmonic(1.0, w, dt, 1000.0), o)[0];
    out.rows.push_back(rel_row("resonant harmonic, T = 2 s, zeta = 0.5 %: SD w^2 / a0", s.sd * w * w,
                               1 / (2 * zeta), 1e-3, "",
                               "closed form 1/(2 zeta), Chopra §3.2 (docs/spectra.md §1.1 definitions)"));
  }
  // Step a_g = 1 m/s^2 from t = 0, zeta = 0: u = (1 - cos wt)/w^2, SD = 2/w^2; T = 1 s puts the peak on a
  // sample (t = 0.5 s), and NJ is exact for a constant input: tolerance 1e-9 (rounding).
  {
    sp::SpectrumOptions o;
    o.periods = {1.0};
    o.dampings = {0.0};
    o.short_period = sp::ShortPeriodMode::None;
    TimeSeries step;
    step.dt = dt;
    step.values.assign(2001, 1.0);
    const double w1 = 2 * kPi;
    const auto s = sp::response_spectrum(step, o)[0];
    out.rows.push_back(rel_row("step load, T = 1 s, zeta = 0: SD w^2 / a", s.sd * w1 * w1, 2.0, 1e-9, "",
                               "closed form 2 (u = (1 - cos wt) a/w^2), Chopra §4.3"));
  }
  // Rigid oscillator: T = 0.01 s under a 1 Hz sine: PSA/PGA = 1/(1 - (T f)^2) = 1.0001 (steady state);
  // tolerance 1e-3 covers the transient (amplitude (T f) = 1 % of a free vibration decaying at 5 %).
  std::vector<double> ts, ra;
  {
    sp::SpectrumOptions o;
    o.periods = {0.01};
    o.dampings = {0.05};
    const auto s = sp::response_spectrum(harmonic(1.0, 2 * kPi, 0.005, 20.0), o)[0];
    out.rows.push_back(rel_row("PSA(T = 0.01 s) / PGA, 1 Hz sine", s.psa, 1.0 / (1.0 - 1e-4), 1e-3, "",
                               "closed form PSA(T -> 0) -> PGA (docs/spectra.md §1.1)"));
  }
  // Plot: the resonance build-up, u w^2 / a0 against the envelope (1 - exp(-zeta w t)) / (2 zeta).
  {
    auto& p = out.figure.emplace().panels.emplace_back();
    out.figure->title = "SDOF at resonance, zeta = 0.5 %";
    p.xlabel = "cycles", p.ylabel = "SD w^2 / a0";
    for (int n = 1; n <= 60; ++n) {
      sp::SpectrumOptions o;
      o.periods = {T};
      o.dampings = {zeta};
      const double dur = n * 10.0 * T;
      ts.push_back(dur / T);
      ra.push_back(sp::response_spectrum(harmonic(1.0, w, dt, dur), o)[0].sd * w * w);
    }
    std::vector<double> env;
    for (double c : ts) env.push_back((1 - std::exp(-zeta * w * c * T)) / (2 * zeta));
    p.series = {series("slosh NJ", ts, ra, "points"), series("envelope (1 - e^-zwt)/(2 zeta)", ts, env)};
  }
  return out;
}

// FFT method against NJ at the study's 0.5 % damping on a synthetic motion (no external fixture exists at
// 0.5 %, docs/spectra.md). Tolerance 1 %: the FFT method's trailing pad of ln(100)/(zeta w) lets 1 % of the
// end-of-record response wrap around (docs/spectra.md §1.5; it measured 0.4 % on RSN8883 against the
// 0.5 % asked there; on this shorter record the response at the end is larger relative to the peak). Periods
// >= 50 dt, where linear and band-limited interpolation see the same input.
CaseOutput run_fft_vs_nj(const CaseEnv&) {
  sp::SynthParams sy;
  sy.magnitude = 6.5, sy.distance_km = 20.0, sy.seed = 7, sy.dt = 0.01;
  auto ag = sp::synthesize(sy);
  // 20 s of zeros after the record: the free vibration after the end (where a lightly damped long-period
  // oscillator may peak) is then seen by NJ too, as by the zero-padded FFT.
  ag.values.resize(ag.values.size() + static_cast<std::size_t>(20.0 / ag.dt), 0.0);
  sp::SpectrumOptions o;
  o.periods = {0.5, 1.0, 2.0, 3.0, 5.0, 10.0};
  o.dampings = {0.005};
  const auto nj = sp::response_spectrum(ag, o);
  o.method = sp::SpectrumMethod::Fft;
  const auto ff = sp::response_spectrum(ag, o);
  std::vector<double> a, b;
  for (std::size_t i = 0; i < nj.size(); ++i) a.push_back(nj[i].sd), b.push_back(ff[i].sd);
  CaseOutput out;
  out.rows.push_back(
      worst_rel("SD at 0.5 %, FFT method against NJ", o.periods, b, a, 1e-2, "m",
                "NJ (docs/spectra.md §1.2) as reference; tol 1 % = the 1 % decay pad, docs/spectra.md §1.5"));
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title = "SD at 0.5 %: FFT against NJ, synthetic M6.5 R20 km";
  p.xlabel = "period (s)", p.ylabel = "SD (m)", p.logx = p.logy = true;
  p.series = {series("NJ", o.periods, a, "linespoints"), series("FFT", o.periods, b, "points")};
  out.settings = {{"synthetic", {{"magnitude", 6.5}, {"distance_km", 20.0}, {"seed", 7}, {"dt", 0.01}}}};
  return out;
}

Case make(std::string id, std::string title, std::vector<std::string> files,
          CaseOutput (*fn)(const CaseEnv&)) {
  Case c;
  c.id = std::move(id);
  c.group = "spectra";
  c.title = std::move(title);
  c.shared_files = std::move(files);
  c.run = fn;
  return c;
}

}  // namespace

std::vector<Case> spectra_cases(Level) {
  const std::string ref = "spectra-reference/";
  return {
      make("spectra.F1-peer", "PEER NGA-West2 spectra of RSN8883/8884 (fixture F1)",
           {ref + "derived/peer_nga_west2_RSN8883_RSN8884_psa.csv",
            ref + "pyrotd/RSN8883_14383980_13849360.AT2", ref + "pyrotd/RSN8883_14383980_13849090.AT2",
            ref + "pyrotd/RSN8884_14383980_13873360.AT2", ref + "pyrotd/RSN8884_14383980_13873090.AT2"},
           run_f1),
      make("spectra.F2-boore", "Boore TSPP smc2psa spectra of A-CAT090/180 (fixture F2)",
           {ref + "derived/smc2psa_A-CAT090_A-CAT180_damp0.05.csv", ref + "pyrotd/A-CAT090.AT2.smc",
            ref + "pyrotd/A-CAT180.AT2.smc"},
           run_f2),
      make("spectra.F5-chopra", "Chopra's El Centro peak deformations (fixture F5)",
           {ref + "derived/chopra_elcentro_published_D.csv", "records/elcentro_1940_NS_1559pts.AT2"}, run_f5),
      make("spectra.closed-forms", "SDOF closed forms: resonance 1/(2 zeta) at 0.5 %, step load, rigid limit",
           {}, run_closed_forms),
      make("spectra.fft-vs-nj", "FFT method against Nigam-Jennings at 0.5 % damping (synthetic motion)", {},
           run_fft_vs_nj),
  };
}

}  // namespace slosh::pipeline::verify
