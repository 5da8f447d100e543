// The roof impact at the study's 95 % fill (docs/solver.md §8, "The roof at 95 %"): the 3 m box filled to
// D = 2.85 m (freeboard 0.15 m), Kobe KJMA 000 at 0.6 g over its strong-motion window, at dx 0.1 and 0.07 m,
// one case per formulation. There is no reference for the impact: the rows report the roof-force peak, the
// largest impulse of one impact and the impulse over the window at both resolutions (the finer against the
// coarser), so that verify.html shows how far the impact is from converged. Mass and containment
// are checked as in every run. Full level only: the accurate case takes about 1.4 h on 2 cores with its two
// relaxations, the paper formulation's longer (measured times in docs/solver.md §8).
#include <cmath>

#include <fmt/format.h>

#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"
#include "slosh/spectra/metrics.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

using sph::series;

constexpr const char* kRecord = sph::kKobeRecord;
constexpr double kPga = 0.6;    ///< g, the study's scaling
using analysis::kImpactWindow;  // s, the study's "one impact" window (Table 3)
const std::vector<double> kDx = {0.1, 0.07};

/// The record from 1 s before 5 % to 95 % Arias intensity (the study's strong-motion window,
/// docs/study.md), shifted to start at t = 0: the tank is at rest before it.
TimeSeries strong_motion(const TimeSeries& ag) {
  const double t0 = std::max(0.0, spectra::arias_time(ag, 0.05) - 1.0), t1 = spectra::arias_time(ag, 0.95);
  TimeSeries w;
  w.dt = ag.dt, w.units = ag.units;
  for (std::size_t i = 0; i < ag.size(); ++i)
    if (ag.time(i) >= t0 && ag.time(i) <= t1) w.values.push_back(ag.values[i]);
  return w;
}

struct RoofMeasure {
  double peak_kN = 0, impact_Ns = 0, window_Ns = 0;
};

RoofMeasure measure(const SimRun& r) {
  RoofMeasure m;
  for (double v : r.probes.roof_peak) m.peak_kN = std::max(m.peak_kN, v / 1000);
  m.impact_Ns = analysis::max_window_sum(r.probes.roof_impulse,
                                         analysis::whole_intervals(kImpactWindow, r.config.output_dt));
  for (double v : r.probes.roof_impulse) m.window_Ns += v;
  return m;
}

std::string sim_name(double dx, const std::string& formulation) {
  return fmt::format("box3d-kobe95-dx{}-{}", id_number(dx), formulation);
}

CaseOutput run_roof(const CaseEnv& env, const std::string& formulation) {
  CaseOutput out;
  std::vector<RoofMeasure> ms;
  auto& p = out.figure.emplace().panels.emplace_back();
  p.xlabel = "t (s, from the window's start)", p.ylabel = "roof force, peak per 0.01 s (kN)";
  for (double dx : kDx) {
    const SimRun& r = env.sim(sim_name(dx, formulation));
    ms.push_back(measure(r));
    sph::mass_rows(r, out.rows, fmt::format("dx {} m", dx));
    const double h = r.run_json.at("config").at("h_m").get<double>();
    out.notes.push_back(
        fmt::format("dx {} m: 2h = {:.3f} m against the 0.15 m freeboard{}, {:.0f} s", dx, 2 * h,
                    2 * h > 0.15 ? " (the roof's kernel reaches the still liquid)" : "", r.wall_s));
    std::vector<double> kN(r.probes.roof_peak.size());
    for (std::size_t i = 0; i < kN.size(); ++i) kN[i] = r.probes.roof_peak[i] / 1000;
    p.series.push_back(series(fmt::format("dx {} m", dx), r.probes.t, kN));
  }
  const std::string src = "no reference: the finer run against the coarser (reported)";
  const auto row = [&](const char* what, double RoofMeasure::*f, const char* units) {
    out.rows.push_back(info_row(fmt::format("{}, dx {} m (reference: dx {} m)", what, kDx[1], kDx[0]),
                                ms[1].*f, ms[0].*f, units, src));
  };
  row("roof force peak (max upward over every step)", &RoofMeasure::peak_kN, "kN");
  row("largest roof impulse over 0.05 s", &RoofMeasure::impact_Ns, "N s");
  row("roof impulse over the strong-motion window", &RoofMeasure::window_Ns, "N s");
  out.figure->title =
      fmt::format("Roof force, 3 m box at 95 % (freeboard 0.15 m), Kobe KJMA 000 at {} g, {} formulation",
                  kPga, formulation);
  out.settings = {{"record", kRecord},
                  {"pga_g", kPga},
                  {"tank", "box:L=3,B=3,H=3"},
                  {"fill_m", 2.85},
                  {"dx_m", kDx},
                  {"formulation", formulation},
                  {"impact_window_s", kImpactWindow}};
  return out;
}

Case roof_case(const std::string& formulation, const std::filesystem::path& shared) {
  Case c;
  c.id = formulation == "accurate" ? "kobe.box3d-95.roof" : "kobe.box3d-95.roof-" + formulation;
  c.group = "kobe";
  c.title =
      fmt::format("Roof force at 95 % fill, 3D box, Kobe KJMA 000 at {} g, dx {} and {} m, {} formulation",
                  kPga, kDx[0], kDx[1], formulation);
  c.shared_files = {kRecord};
  c.settings = {{"record", kRecord}, {"pga_g", kPga}, {"dx_m", kDx}, {"formulation", formulation}};
  auto ex = solver::Excitation::none();
  double duration = 10.0;  // without the record the case is skipped and never runs
  if (const auto ag = sph::kobe_record(shared, kPga)) {
    const auto w = strong_motion(*ag);
    duration = w.duration();
    ex = solver::Excitation::from_record(
        w, fmt::format("kobe_1995_KJMA_000.AT2 scaled to {} g, 1 s before 5 % to 95 % Arias", kPga));
  }
  for (double dx : kDx) {
    auto cfg = sph::config("box:L=3,B=3,H=3", 2.85, 3, dx, duration);
    cfg.formulation = formulation;
    solver::apply_formulation(cfg, [](std::string_view) { return false; });
    cfg.excitation = ex;
    c.sims.push_back({sim_name(dx, formulation), cfg, true});
  }
  c.run = [formulation](const CaseEnv& env) { return run_roof(env, formulation); };
  return c;
}

}  // namespace

std::vector<Case> roof_cases(Level level, const std::filesystem::path& shared) {
  if (level == Level::Quick) return {};
  return {roof_case("accurate", shared), roof_case("paper", shared)};
}

}  // namespace slosh::pipeline::verify
