// Resonant-pulse cases (docs/solver.md section 8): the study's own tanks (the 3 x 3 m box, D = 2 m, in 3D and
// as its 2D x-z slice; the R = 1.744 m cylinder) at rest, two cycles of base acceleration at the linear
// first-mode frequency, then free decay. Period and damping come from least-squares damped-sinusoid fits to
// the base shear and to the wall elevation at 2h and from the decay of the kinetic energy, over the decay
// only: no initial lattice staircase, and the three estimators read different probes. The accurate
// formulation is checked; the paper's, at the same resolution, is reported beside it.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

using sph::series;

/// One resolution of a pulse case; rtol / zeta_max NaN: reported only.
struct PulseRes {
  double dx = 0.1, rtol = kNaN, zeta_max = kNaN;
};

struct PulseSpec {
  std::string id, tank;
  int dim = 3;
  double fill = 2.0;
  std::vector<PulseRes> res;     ///< coarse to fine, accurate formulation
  std::vector<double> paper_dx;  ///< the paper formulation's runs beside them (reported)
  std::string tol_source;
  /// Pulse amplitude, g: wall amplitudes 0.10-0.15 m (a/L ~ 0.05; the third-order frequency shift of a
  /// standing wave of that height, Tadjbakhsh & Keller 1960, is below 0.3 %).
  double a0_g = 0.02;
  double decay_periods = 5.0;  ///< free decay after the pulse, linear periods
  bool whole_budget = false;   ///< SimRequest::whole_budget
  std::string integrator = solver::SimulationConfig{}.integrator;  ///< of the accurate formulation's runs
};

/// The pulse: a0 sin(2 pi t / T1) for two linear periods from rest, then none.
solver::SimulationConfig pulse_config(const PulseSpec& s, double dx, const std::string& formulation) {
  auto cfg = sph::config(s.tank, s.fill, s.dim, dx, 1.0);
  cfg.formulation = formulation;
  solver::apply_formulation(cfg, [](std::string_view) { return false; });
  if (formulation == "accurate") cfg.integrator = s.integrator;
  const double T1 = sph::linear_period(cfg);
  cfg.excitation = solver::Excitation::harmonic(s.a0_g * kGravity, 1.0 / T1);
  cfg.excitation.cycles = 2.0;
  cfg.excitation.label += ",cycles=2";
  cfg.probe_inset = 2 * cfg.smoothing_length();
  cfg.duration = std::ceil((2.0 + s.decay_periods) * T1 * 10.0) / 10.0;
  return cfg;
}

std::string pulse_id(const solver::SimulationConfig& c) {
  const bool other = c.integrator != solver::SimulationConfig{}.integrator;
  return fmt::format("{}-pulse-{}{}-dx{}", sph::geometry_name(c), c.formulation,
                     other ? "-" + c.integrator : "", id_number(c.dx));
}

struct PulseResult {
  double T1 = kNaN, error = kNaN, zeta = kNaN;
};

/// The rows of one run: the base-shear fit's period (against T1) and damping, checked where `r` has bounds;
/// the elevation fit and the energy decay beside them, and the agreement of the three damping estimates.
PulseResult pulse_rows(const SimRun& run, const PulseRes& r, const std::string& tol_source,
                       std::vector<Row>& rows) {
  const auto& c = run.config;
  const double T1 = sph::linear_period(c);
  const auto est = estimate_damping(run.probes, 2.5 * T1, T1, 0.02);  // from half a period after the pulse
  const std::string at = fmt::format("{} formulation, dx = {} m (L/dx = {:.0f})", c.formulation, c.dx,
                                     (c.tank.is_box() ? c.tank.length : 2 * c.tank.radius) / c.dx);
  const bool checked = std::isfinite(r.rtol);
  const std::string lin = "linear period docs/analytic.md §2.2/§2.3";
  Row p = checked ? rel_row("first-mode period, base-shear fit, " + at, est.shear.period, T1, r.rtol, "s",
                            lin + "; tolerance " + tol_source)
                  : info_row("first-mode period, base-shear fit, " + at, est.shear.period, T1, "s",
                             lin + " (reported)");
  p.note = fmt::format("error {:+.2f} %; wall elevation fit {:.4f} s ({:+.2f} %)",
                       100 * (est.shear.period / T1 - 1), est.eta.period, 100 * (est.eta.period / T1 - 1));
  rows.push_back(p);
  const std::string water = "water 0.5 % (docs/solver.md §1 'Numerical damping')";
  Row z = checked ? max_row("damping ratio, base-shear fit, " + at, est.shear.damping, r.zeta_max, "",
                            "bound " + tol_source)
                  : info_row("damping ratio, base-shear fit, " + at, est.shear.damping, 0.005, "",
                             water + ", reported");
  z.note = fmt::format("+- {:.4f}, rms residual {:.1f} % of max", est.shear.damping_se,
                       100 * est.shear.rms_residual);
  rows.push_back(z);
  rows.push_back(sph::sinusoid_row("damping ratio, wall elevation (2h) fit, " + at, est.eta, water));
  Row e = info_row("damping ratio, decay of the kinetic energy's peaks, " + at, est.energy.damping, 0.005, "",
                   water);
  e.note = fmt::format("{} half-period peaks", est.energy.peaks);
  rows.push_back(e);
  const double zs[] = {est.shear.damping, est.eta.damping, est.energy.damping};
  const auto [lo, hi] = std::minmax_element(std::begin(zs), std::end(zs));
  const bool finite = std::all_of(std::begin(zs), std::end(zs), [](double v) { return std::isfinite(v); });
  const double spread = finite ? (*hi - *lo) / *hi : kNaN;  // a failed estimate fails the row
  // Three estimators of one decay from different probes must agree: 25 % of the largest (docs/solver.md
  // section 8; measured 1-6 % on the accurate runs).
  const std::string agree = "docs/solver.md §8: the three estimates of one decay agree within 25 %";
  rows.push_back(
      checked ? max_row("spread of the three damping estimates / largest, " + at, spread, 0.25, "", agree)
              : info_row("spread of the three damping estimates / largest, " + at, spread, 0.25, "",
                         agree + " (reported)"));
  sph::mass_rows(run, rows, at);
  return {T1, est.shear.period / T1 - 1, est.shear.damping};
}

void convergence_rows(const std::vector<double>& dxs, const std::vector<PulseResult>& res,
                      std::vector<Row>& rows) {
  std::vector<double> err, zeta;
  for (const auto& r : res) err.push_back(std::abs(r.error)), zeta.push_back(r.zeta);
  const auto pe = fit_power_law(dxs, err), pz = fit_power_law(dxs, zeta);
  Row o = info_row("observed order of |period error| vs dx (accurate)", pe.order, 1.0, "",
                   "convergence study over 3 resolutions (reported: the error changes sign near L/dx 30)");
  o.note = fmt::format("errors {:+.2f} / {:+.2f} / {:+.2f} %", 100 * res[0].error, 100 * res[1].error,
                       100 * res[2].error);
  rows.push_back(o);
  Row q = min_row("observed order of the damping ratio vs dx (accurate; must fall with dx)", pz.order, 0.0,
                  "", "convergence study over 3 resolutions (docs/study.md §5); bound order > 0");
  q.note = fmt::format("zeta {:.4f} / {:.4f} / {:.4f}", zeta[0], zeta[1], zeta[2]);
  rows.push_back(q);
}

CaseOutput run_pulse(const CaseEnv& env, const PulseSpec& s) {
  CaseOutput out;
  auto& fig = out.figure.emplace();
  fig.title = fmt::format("Resonant pulse ({} g, 2 cycles) then free decay, {}D {}, D = {} m", s.a0_g, s.dim,
                          s.tank, s.fill);
  auto& p = fig.panels.emplace_back();
  p.xlabel = "t (s)", p.ylabel = "(eta+ - eta-)/2 at 2h (m)";
  std::vector<double> dxs;
  std::vector<PulseResult> acc;
  json runs = json::array();
  auto one = [&](const PulseRes& r, const std::string& formulation) {
    const auto cfg = pulse_config(s, r.dx, formulation);
    const SimRun& run = env.sim(pulse_id(cfg));
    const auto res = pulse_rows(run, r, s.tol_source, out.rows);
    p.series.push_back(
        series(fmt::format("{} dx = {} m", formulation, r.dx), run.probes.t, antisymmetric(run.probes)));
    runs.push_back({{"formulation", formulation},
                    {"dx_m", r.dx},
                    {"duration_s", cfg.duration},
                    {"particles", run.run_json["particles"]},
                    {"steps", run.run_json["steps"]},
                    {"wall_s", run.wall_s},
                    {"period_error", finite_or_null(res.error)},
                    {"damping", finite_or_null(res.zeta)}});
    return res;
  };
  for (const auto& r : s.res) dxs.push_back(r.dx), acc.push_back(one(r, "accurate"));
  for (double dx : s.paper_dx) one(PulseRes{dx}, "paper");
  if (acc.size() >= 3) convergence_rows(dxs, acc, out.rows);
  out.settings = {{"tank", s.tank}, {"fill_m", s.fill},
                  {"dim", s.dim},   {"a0_g", s.a0_g},
                  {"cycles", 2},    {"decay_periods", s.decay_periods},
                  {"runs", runs},   {"analysis_from_T1", 2.5}};
  return out;
}

Case pulse_case(const PulseSpec& s) {
  Case c;
  c.id = s.id;
  c.group = "sph";
  const bool other = s.integrator != solver::SimulationConfig{}.integrator;
  c.title = fmt::format("Resonant pulse: first-mode period and damping, accurate formulation{}{}, {}D {}",
                        other ? " with the " + s.integrator + " integrator" : "",
                        s.res.size() >= 3 ? " (convergence)" : "", s.dim, s.tank);
  json dx = json::array();
  for (const auto& r : s.res) {
    const auto cfg = pulse_config(s, r.dx, "accurate");
    c.sims.push_back({pulse_id(cfg), cfg, s.whole_budget});
    dx.push_back(r.dx);
  }
  for (double d : s.paper_dx) {
    const auto cfg = pulse_config(s, d, "paper");
    c.sims.push_back({pulse_id(cfg), cfg, s.whole_budget});
  }
  c.settings = {
      {"tank", s.tank}, {"fill_m", s.fill},          {"dim", s.dim}, {"dx_m", dx}, {"paper_dx_m", s.paper_dx},
      {"a0_g", s.a0_g}, {"integrator", s.integrator}};
  c.run = [s](const CaseEnv& env) { return run_pulse(env, s); };
  return c;
}

}  // namespace

std::vector<Case> sph_pulse_cases(Level level) {
  const bool quick = level == Level::Quick;
  const std::string box = "box:L=3,B=3,H=3", cyl = "cylinder:R=1.744,H=3";
  std::vector<Case> cs;
  // 2D slice of the study's box: L/dx = 15, 30, 60; docs/solver.md §8 bounds at L/dx 60.
  PulseSpec b2{"sph.box2d.pulse",
               box,
               2,
               2.0,
               {{0.2}, {0.1}, {0.05, 0.005, 0.01}},
               {0.1},
               "docs/solver.md §8 (2D, L/dx = 60: 0.5 %, zeta <= 1 %)"};
  cs.push_back(pulse_case(b2));
  // 3D box and cylinder at L/dx = 15 (quick); full adds L/dx = 30 and the paper formulation beside.
  const std::string tol3 = "docs/solver.md §8 (3D: L/dx 15: 4 %, zeta <= 3 %; L/dx 30: 1.5 %, zeta <= 1.5 %)";
  for (const auto& [id, tank] : {std::pair{"sph.box3d.pulse", box}, std::pair{"sph.cyl3d.pulse", cyl}}) {
    PulseSpec s{id, tank, 3, 2.0, {{0.2, 0.04, 0.03}}, {}, tol3};
    if (!quick) s.res.push_back({0.1, 0.015, 0.015}), s.paper_dx = {0.2};
    s.whole_budget = !quick;  // quick: one core each, beside the other simulations (see sph.box3d.decay-h)
    cs.push_back(pulse_case(s));
  }
  // The one-evaluation Verlet step (docs/solver.md §1) on the 3D box and cylinder, with the bounds of their
  // predictor-corrector runs above: the integrator of the quick preset.
  for (const auto& [id, tank] :
       {std::pair{"sph.box3d.pulse-verlet", box}, std::pair{"sph.cyl3d.pulse-verlet", cyl}}) {
    PulseSpec v{id, tank, 3, 2.0, {{0.2, 0.04, 0.03}}, {}, tol3};
    v.integrator = "verlet";
    if (!quick) v.res.push_back({0.15, 0.04, 0.03});  // the quick preset's dx, L/dx 15's bounds
    cs.push_back(pulse_case(v));
  }
  return cs;
}

}  // namespace slosh::pipeline::verify
