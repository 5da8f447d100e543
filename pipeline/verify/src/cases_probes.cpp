// Where the wall elevation is read (docs/solver.md §3): each reading of the probes (the line 2h inside the
// wall, the line h further in, and their extrapolation to the wall) against the linear modal solution
// evaluated at its own x, under small harmonic base motion off resonance, 2D at L/dx = 60.
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

using sph::series;

/// Amplitude of the response at the forcing frequency f: least squares of y on sin and cos of 2 pi f t, plus
/// the same at 2f (the first mode's free vibration, f1 = 2f, which the ramp leaves in the undamped reference
/// and the damped liquid loses) and a constant (Eigen's small dense QR).
double forced_amplitude(const std::vector<double>& t, const std::vector<double>& y, double f) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(t.size()), 5);
  Eigen::VectorXd b(static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double w = 2 * kPi * f * t[i];
    A.row(static_cast<Eigen::Index>(i)) << std::sin(w), std::cos(w), std::sin(2 * w), std::cos(2 * w), 1.0;
    b(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  return std::hypot(x(0), x(1));
}

/// (pos - neg) / 2: the antisymmetric part, which cancels a common still-level bias of the two sides.
std::vector<double> odd(const std::vector<double>& pos, const std::vector<double>& neg) {
  std::vector<double> o(pos.size());
  for (std::size_t i = 0; i < o.size(); ++i) o[i] = 0.5 * (pos[i] - neg[i]);
  return o;
}

CaseOutput run_probe_lines(const CaseEnv& env, const std::string& id, const std::string& paper_id, double t0,
                           double f) {
  const SimRun& r = env.sim(id);
  const auto& c = r.config;
  CaseOutput out;
  auto& fig = out.figure.emplace();
  fig.title = fmt::format(
      "Wall elevation readings against the modal solution at their own x, {}, dx = {} m, "
      "{} formulation",
      c.tank.spec(), c.dx, c.formulation);
  sph::probe_reading_rows(r, t0, f, true, out.rows, &fig);
  sph::mass_rows(r, out.rows, "probe lines");
  // The paper formulation at the same dx, reported beside (docs/solver.md §3: its lines read 7-12 % low).
  const SimRun& rp = env.sim(paper_id);
  std::vector<Row> paper;
  sph::probe_reading_rows(rp, t0, f, false, paper, nullptr);
  for (auto& row : paper) row.quantity = "paper formulation: " + row.quantity;
  out.rows.insert(out.rows.end(), paper.begin(), paper.end());
  const json& m = r.run_json.at("model_tank");
  out.settings = {{"tank", c.tank.spec()},
                  {"fill_m", c.fill},
                  {"dim", c.dim},
                  {"dx_m", c.dx},
                  {"formulation", c.formulation},
                  {"motion", c.excitation.label},
                  {"window_s", {t0, c.duration}},
                  {"probe_x_m", {m.at("probe_x_m"), m.at("probe_x_outer_m")}},
                  {"alpha", c.alpha},
                  {"delta", c.delta},
                  {"paper_alpha", rp.config.alpha},
                  {"paper_delta", rp.config.delta}};
  return out;
}

}  // namespace

void sph::probe_reading_rows(const SimRun& r, double t0, double f, bool checked, std::vector<Row>& rows,
                             plot::Figure* fig) {
  const auto& c = r.config;
  const json& m = r.run_json.at("model_tank");
  const double half = m.at("half_length_x_m").get<double>(), D = m.at("still_depth_m").get<double>();
  Tank tank = c.tank;
  tank.length = 2 * half;
  TimeSeries ag;
  ag.dt = 0.005;
  for (double t = 0; t <= c.duration + 1e-9; t += ag.dt) ag.values.push_back(c.excitation.at(t));
  analytic::ModalOptions mo;
  mo.modes = 8;
  std::vector<double> ta(ag.size());
  for (std::size_t i = 0; i < ta.size(); ++i) ta[i] = static_cast<double>(i) * ag.dt;
  const auto& p = r.probes;
  const double x1 = m.at("probe_x_m").get<double>(), x2 = m.at("probe_x_outer_m").get<double>();
  struct Reading {
    std::string name;
    double x;
    std::vector<double> sph;
  };
  const std::vector<Reading> readings = {
      {fmt::format("line {:.4f} m (2h) inside the wall", half - x1), x1, odd(p.eta_pos, p.eta_neg)},
      {fmt::format("line {:.4f} m (3h) inside the wall", half - x2), x2,
       odd(p.eta_pos_outer, p.eta_neg_outer)},
      {"extrapolated to the wall (tilt -a_g x / g removed, eta_w + c s^2)", half,
       odd(p.eta_wall_pos, p.eta_wall_neg)}};
  const auto ts = slice(p.t, p.t, t0, c.duration);
  for (const auto& rd : readings) {
    const auto an = interp(ta, analytic::wall_elevation(tank, D, ag, mo, rd.x, 0.0), p.t);
    const auto s = slice(p.t, rd.sph, t0, c.duration), a = slice(p.t, an, t0, c.duration);
    const std::string q = "amplitude at the forcing frequency, (eta+ - eta-)/2, " + rd.name;
    const std::string src =
        "docs/analytic.md §4 recipe 2 (8 modes) at the same x, least-squares harmonic amplitude after the "
        "ramp";
    const double ms = forced_amplitude(ts, s, f), ma = forced_amplitude(ts, a, f);
    rows.push_back(checked
                       ? rel_row(q, ms, ma, 0.03, "m", src + "; bound 3 % at L/dx >= 60 (docs/solver.md §3)")
                       : info_row(q, ms, ma, "m", src + "; reported (the 3 % case runs at L/dx = 60)"));
    rows.push_back(
        info_row("correlation with the modal solution, " + rd.name, pearson(s, a), 1.0, "", "reported"));
    if (!fig) continue;
    auto& panel = fig->panels.emplace_back();
    panel.title = rd.name;
    panel.xlabel = "t (s)", panel.ylabel = "(eta+ - eta-)/2 (m)";
    panel.series = {sph::series("SPH", p.t, rd.sph), sph::series("modal solution at the same x", p.t, an)};
  }
}

/// 2D box 0.6 m long, D = 0.2 m (D/L = 1/3, as the 2D free decay), dx = 0.01 m (L/dx = 60): 0.03 g at half
/// the first-mode frequency, ramped in over 1.5 forcing periods, then 2.5 steady periods compared. The
/// accurate formulation (docs/solver.md §8) is checked; the paper formulation with the coarse-run terms of
/// the harmonic case (alpha = 0.01, delta-SPH 0.1, docs/solver.md §1) is reported beside it.
Case probe_lines_case() {
  const std::string tank = "box:L=0.6,B=0.6,H=0.4";
  auto make = [&](const std::string& formulation) {
    auto cfg = sph::config(tank, 0.2, 2, 0.01, 8.0);
    cfg.formulation = formulation;
    if (formulation == "paper") cfg.alpha = 0.01, cfg.delta = 0.1;
    solver::apply_formulation(
        cfg, [&](std::string_view k) { return formulation == "paper" && (k == "alpha" || k == "delta"); });
    return cfg;
  };
  auto cfg = make("accurate"), paper = make("paper");
  const double f = 0.5 / sph::linear_period(cfg), ramp = 1.5 / f;
  for (auto* x : {&cfg, &paper}) {
    x->duration = std::ceil((ramp + 2.5 / f) * 10.0) / 10.0;
    x->excitation = sph::ramped_harmonic(0.03 * kGravity, f, x->duration);
  }
  const std::string id = fmt::format("box2d-probes-accurate-dx{}", id_number(cfg.dx));
  const std::string paper_id = fmt::format("box2d-probes-dx{}", id_number(paper.dx));
  Case c;
  c.id = "sph.box2d.probe-lines";
  c.group = "sph";
  c.title =
      "Wall elevation readings (2h, 3h, wall extrapolation) against linear theory at their own x, 2D, "
      "accurate formulation";
  c.sims = {{id, cfg}, {paper_id, paper}};
  c.settings = {{"tank", tank}, {"fill_m", 0.2}, {"dim", 2}, {"dx_m", 0.01}, {"a0_g", 0.03}, {"f_hz", f}};
  c.run = [id, paper_id, ramp, f](const CaseEnv& env) { return run_probe_lines(env, id, paper_id, ramp, f); };
  return c;
}

}  // namespace slosh::pipeline::verify
