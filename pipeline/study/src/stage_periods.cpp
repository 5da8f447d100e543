// Stages per tank and fill: periods (the analytic first-mode periods), freedecay/TANK-FILL (the SPH
// damping check and Table 2's SPH periods) and, with a relaxed packing, packing/TANK-FILL (the relaxed state
// that the cases and the damping check of a tank and fill start from).
#include <cmath>

#include <fmt/format.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/error.hpp"
#include "slosh/pipeline/probes.hpp"
#include "slosh/solver/simulation.hpp"
#include "stages.hpp"

namespace slosh::pipeline::detail {
namespace fs = std::filesystem;

bool shares_packing(const Study& st) { return st.solver.config.packing == "relaxed"; }

std::string packing_id(const Study& st, const std::string& tank, double fill) {
  return "packing/" + tank + "-" + fill_percent(st.tank(tank).tank, fill);
}

std::string packing_file(const Study& st, const std::string& tank, double fill) {
  return packing_id(st, tank, fill) + ".bin";
}

namespace {

json run_packing(Context& c, const Study& st, const std::string& tank, double fill) {
  auto cfg = base_config(st.tank(tank).tank, fill, st.solver);
  const std::string rel = packing_file(st, tank, fill);
  cfg.packing_state = c.path(rel);
  cfg.threads = c.threads();
  std::error_code ec;
  if (c.force()) fs::remove(cfg.packing_state, ec);
  const auto s = solver::prepare_packing(cfg, c.cancel_flag());
  if (s.interrupted)
    throw CancelledError(
        fmt::format("interrupted after {} relaxation iterations; nothing written, the next "
                    "run relaxes again",
                    s.iterations));
  if (!s.converged)
    c.warn(
        fmt::format("{}: the relaxation stopped at its cap of {} iterations, {:.3g} m/s^2 left (tolerance "
                    "{:.3g}); the runs start from the state of the lowest residual",
                    packing_id(st, tank, fill), s.iterations, s.residual, s.tolerance));
  return {{"files", {rel}},
          {"iterations", s.iterations},
          {"residual_m_s2", s.residual},
          {"converged", s.converged},
          {"read", s.read},
          {"wall_s", s.wall_s}};
}

/// The damping check's resonant pulse from rest (docs/solver.md section 8, `sph.*.pulse`): two cycles of
/// 0.02 g at the linear first-mode period, then periods.free_decay_duration of free decay.
constexpr double kPulseG = 0.02;
constexpr int kPulseCycles = 2;

double first_period(const Study& st, const std::string& tank, double fill) {
  return analytic::sloshing_modes(st.tank(tank).tank, fill, 1).at(0).period;
}

/// Period and damping of a free decay. From a released tilt: the zero-crossing fit the verification cases
/// use (fit_released_tilt) and its error against the linear period T1, and the three estimates of
/// docs/solver.md section 8 that do not rest on one probe's crossings (damped-sinusoid fits to the base
/// shear and to the antisymmetric wall elevation, the sloshing energy's decrement), all from T1/2 on. After
/// a pulse (from t0 = half a period after it): the base-shear fit gives the period and damping, as in the
/// verification cases.
json free_decay_measure(const analysis::Probes& p, double T1, bool pulse) {
  json out = {{"period_linear_s", T1}};
  double t0 = 0.5 * T1, period = T1, zeta = 0.02;
  if (!pulse) {
    const auto fit = analysis::fit_released_tilt(p, T1);
    out["crossings"] = fit.crossings.size(), out["peaks"] = fit.peak_a.size();
    if (std::isfinite(fit.period)) period = fit.period, out["period_s"] = fit.period;
    if (std::isfinite(fit.damping)) zeta = fit.damping, out["damping_ratio"] = fit.damping;
  } else {
    t0 = (kPulseCycles + 0.5) * T1;
  }
  const auto e = analysis::estimate_damping(p, t0, period, zeta);
  const auto put = [&](const char* key, double v) {
    if (std::isfinite(v)) out[key] = v;
  };
  if (pulse && e.shear.converged) out["period_s"] = e.shear.period, out["damping_ratio"] = e.shear.damping;
  if (out.contains("period_s")) out["period_error"] = out["period_s"].get<double>() / T1 - 1;
  put("damping_shear_fit", e.shear.converged ? e.shear.damping : analysis::kNaN);
  put("damping_eta_fit", e.eta.converged ? e.eta.damping : analysis::kNaN);
  put("damping_energy", e.energy.damping);
  out["from_s"] = t0;
  return out;
}

json run_free_decay(Context& c, const Study& st, const std::string& tank, double fill) {
  auto cfg = free_decay_config(st, tank, fill);
  const bool pulse = shares_packing(st);
  if (pulse) cfg.packing_state = c.out_dir() / packing_file(st, tank, fill);
  const std::string dir = free_decay_id(st, tank, fill);
  run_solver(c, cfg, dir);
  json m = free_decay_measure(analysis::read_probes(c.out_dir() / (dir + "/probes.csv")),
                              first_period(st, tank, fill), pulse);
  m["files"] = {dir + "/probes.csv"};
  m["tank"] = tank;
  m["fill_m"] = fill;
  m["start"] = pulse ? "pulse" : "tilt";
  if (pulse)
    m["pulse_a0_g"] = kPulseG, m["pulse_cycles"] = kPulseCycles;
  else
    m["amplitude_m"] = cfg.initial_tilt;
  m["duration_s"] = cfg.duration;
  return m;
}

}  // namespace

void add_packing_task(TaskGraph& g, const Study& st, const std::string& tank, double fill) {
  const std::string id = packing_id(st, tank, fill);
  if (g.contains(id)) return;
  // Not in heavy_work(): a shard or rank that runs a case runs its packing task too (an upstream task).
  g.add({.id = id,
         .kind = "packing",
         .inputs = {{"key",
                     json::parse(solver::packing_key(base_config(st.tank(tank).tank, fill, st.solver)))}},
         .version = "1",
         .heavy = true,
         .run = [st, tank, fill](Context& c) { return run_packing(c, st, tank, fill); }});
}

std::vector<std::pair<std::string, double>> free_decay_runs(const Study& st) {
  std::vector<std::pair<std::string, double>> runs;
  if (st.periods.sph_free_decay) {
    for (const auto& t : st.tanks)
      for (double f : st.period_fills) runs.emplace_back(t.name, f);
  } else if (st.periods.damping_check) {
    runs.emplace_back(st.tanks.front().name, st.case_fills.front());
  }
  return runs;
}

solver::SimulationConfig free_decay_config(const Study& st, const std::string& tank, double fill) {
  auto cfg = base_config(st.tank(tank).tank, fill, st.solver);
  cfg.duration = st.periods.free_decay_duration;
  cfg.excitation = solver::Excitation::none();
  if (!shares_packing(st)) {
    cfg.initial_tilt = st.periods.free_decay_amplitude;
    return cfg;
  }
  const double T1 = first_period(st, tank, fill);
  cfg.excitation = solver::Excitation::parse(
      fmt::format("harmonic:a0={}g,f={:.17g},cycles={}", kPulseG, 1.0 / T1, kPulseCycles));
  cfg.duration += kPulseCycles * T1;
  return cfg;
}

std::string free_decay_id(const Study& st, const std::string& tank, double fill) {
  return "freedecay/" + tank + "-" + fill_percent(st.tank(tank).tank, fill);
}

void add_period_tasks(TaskGraph& g, const StageEnv& env) {
  const Study st = env.study;
  json in = {{"fills", st.period_fills}, {"tanks", json::array()}};
  for (const auto& t : st.tanks) in["tanks"].push_back(t.tank.spec());
  g.add({.id = "periods", .kind = "periods", .inputs = in, .run = [st](Context&) {
           json out = json::object();
           for (const auto& t : st.tanks)
             for (double f : st.period_fills)
               out[t.name][fill_percent(t.tank, f)] = analytic::sloshing_modes(t.tank, f, 1).at(0).period;
           return json{{"analytic", out}};
         }});
  json sin = solver_inputs(st);
  sin.erase("solver.window");
  sin.erase("solver.window_start");
  sin.erase("solver.pressure_times");
  for (const auto& [tank, fill] : free_decay_runs(st)) {
    const auto cfg = free_decay_config(st, tank, fill);
    json fin = {{"solver", sin},
                {"config", cfg.result_json()},
                {"tank", st.tank(tank).tank.spec()},
                {"fill", fill},
                {"amplitude", st.periods.free_decay_amplitude},
                {"duration", st.periods.free_decay_duration}};
    std::vector<std::string> deps;
    if (shares_packing(st)) add_packing_task(g, st, tank, fill), deps.push_back(packing_id(st, tank, fill));
    g.add({.id = free_decay_id(st, tank, fill),
           .kind = "freedecay",
           .deps = deps,
           .inputs = fin,
           .version = "3",
           .heavy = true,
           .run = [st, tank = tank, fill = fill](Context& c) { return run_free_decay(c, st, tank, fill); }});
  }
}

}  // namespace slosh::pipeline::detail
