// Stages per case: analytic/CASE (Veletsos modal history at the SPH probe's x), sph/CASE (the solver,
// resumable from its checkpoint), compare/CASE (Pearson correlation and peaks); the solver configuration and
// run shared with stage_periods.cpp.
#include <cmath>

#include <fmt/format.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/probes.hpp"
#include "slosh/solver/simulation.hpp"
#include "slosh/spectra/record.hpp"
#include "stages.hpp"

namespace slosh::pipeline::detail {
namespace fs = std::filesystem;

solver::SimulationConfig base_config(const Tank& tank, double fill, const SolverSettings& s) {
  solver::SimulationConfig c = s.config;
  c.tank = tank;
  c.fill = fill;
  c.probe_inset = s.probe_inset_h * c.smoothing_length();
  c.quiet = true;
  return c;
}

solver::RunSummary run_solver(Context& c, solver::SimulationConfig cfg, const std::string& rel_dir) {
  const fs::path dir = c.out_dir() / rel_dir;
  fs::create_directories(dir);
  const fs::path stamp = dir / "inputs_hash.txt";
  std::error_code ec;
  const bool same = fs::exists(stamp, ec) && read_text_file(stamp) == c.input_hash();
  cfg.resume = !c.force() && same && fs::exists(dir / "checkpoint.bin", ec);
  if (!cfg.resume) {
    fs::remove(dir / "checkpoint.bin", ec);
    write_text_atomic(stamp, c.input_hash());
  }
  cfg.out_dir = dir;
  cfg.threads = c.threads();
  cfg.validate();
  const auto progress = [&](const solver::Progress& p) { c.progress(p.t, p.duration, "s"); };
  solver::RunSummary summary;
  try {
    summary = solver::run_simulation(cfg, progress, c.cancel_flag());
  } catch (const InputError& e) {
    if (!cfg.resume) throw;
    c.warn(fmt::format("cannot resume from {}: {}; starting the case again from t = 0", rel_dir, e.what()));
    fs::remove(dir / "checkpoint.bin", ec);
    cfg.resume = false;
    summary = solver::run_simulation(cfg, progress, c.cancel_flag());
  }
  if (summary.while_relaxing)
    throw CancelledError(
        "interrupted while relaxing the initial packing; the next run starts the case again");
  if (summary.status == solver::RunStatus::Interrupted)
    throw CancelledError(
        fmt::format("interrupted at t = {:.2f} s of {:.2f} s; checkpoint written, the next run resumes",
                    summary.t_end, cfg.duration));
  return summary;
}

json solver_inputs(const Study& st) {
  json j = st.settings_json();
  json s = json::object();
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key().rfind("solver.", 0) == 0 && it.key() != "solver.concurrent_cases") s[it.key()] = it.value();
  return s;
}

namespace {

/// Where the study reads the wall elevation (docs/solver.md section 3): two lines 2h and 3h inside the walls
/// (probe_inset_h h and one h further in) and the wall itself, x measured from the tank centre, m.
struct ProbeLines {
  double h = 0, inner = 0, outer = 0, wall = 0;
};
ProbeLines probe_lines(const Tank& t, const SolverSettings& s) {
  ProbeLines p;
  p.h = s.config.smoothing_length();
  p.wall = t.half_extent_x();
  p.inner = p.wall - s.probe_inset_h * p.h;
  p.outer = p.inner - p.h;
  return p;
}

struct Window {
  double start = 0, duration = 0;
};
Window case_window(const json& motion, const SolverSettings& s) {
  Window w;
  w.start =
      s.window_start == "auto" ? motion.at("window_auto_start").get<double>() : std::stod(s.window_start);
  const double avail = motion.at("duration").get<double>() - w.start;
  if (!(avail > 0)) throw InputError(fmt::format("window start {} s is past the end of the motion", w.start));
  w.duration = s.window > 0 ? std::min(s.window, avail) : avail;
  return w;
}

TimeSeries load_motion(const Context& c, const std::string& motion_task) {
  return spectra::read_record(c.out_dir() / c.upstream(motion_task).at("files")[0].get<std::string>()).accel;
}

TimeSeries slice(const TimeSeries& a, const Window& w) {
  TimeSeries s;
  s.dt = a.dt;
  s.units = a.units;
  const auto i0 = static_cast<std::size_t>(std::llround(w.start / a.dt));
  const auto n = static_cast<std::size_t>(std::llround(w.duration / a.dt)) + 1;
  for (std::size_t i = i0; i < std::min(a.size(), i0 + n); ++i) s.values.push_back(a.values[i]);
  return s;
}

json run_analytic(Context& c, const Study& st, const StudyCase& k) {
  const auto& tk = st.tank(k.tank).tank;
  const auto& mo = c.upstream("motion/" + k.motion);
  const Window w = case_window(mo, st.solver);
  const TimeSeries ag = slice(load_motion(c, "motion/" + k.motion), w);
  analytic::ModalOptions opt;
  opt.modes = st.analytic.modes;
  opt.damping = st.analytic.damping;
  const ProbeLines pl = probe_lines(tk, st.solver);
  // At the same x as each SPH reading (docs/solver.md section 3): the two lines, and the wall.
  const auto pos = analytic::wall_elevation(tk, k.fill, ag, opt, pl.inner, 0.0);
  const auto neg = analytic::wall_elevation(tk, k.fill, ag, opt, -pl.inner, 0.0);
  const auto pos2 = analytic::wall_elevation(tk, k.fill, ag, opt, pl.outer, 0.0);
  const auto neg2 = analytic::wall_elevation(tk, k.fill, ag, opt, -pl.outer, 0.0);
  const auto full = analytic::modal_time_history(tk, k.fill, ag, opt);
  const std::string rel = "cases/" + k.id() + "/analytic.csv";
  double peak = 0, peak_wall = 0;
  write_file_atomic(c.path(rel), [&](std::ostream& o) {
    o << fmt::format(
        "# Veletsos (1984) modal solution, {} modes, damping {} of critical; tank {}, fill {} m; motion {} "
        "window {} s + {} s\n",
        opt.modes, opt.damping, tk.spec(), k.fill, k.motion, w.start, w.duration);
    o << fmt::format(
        "# eta_probe_*: free-surface elevation m at x = +/-{:.4f} m, y = 0 (the SPH probe lines, {:.4f} m "
        "inside the walls); eta_outer_*: at x = +/-{:.4f} m (the SPH outer lines); eta_wall_*: at the walls "
        "x = +/-{} m; base_shear_N: force on the liquid along +x, N\n",
        pl.inner, pl.wall - pl.inner, pl.outer, pl.wall);
    o << "t_s,ag_m_s2,eta_probe_pos_m,eta_probe_neg_m,eta_wall_pos_m,eta_wall_neg_m,base_shear_N,"
         "eta_outer_pos_m,eta_outer_neg_m\n";
    for (std::size_t i = 0; i < pos.size(); ++i) {
      peak = std::max({peak, pos[i], neg[i]});
      peak_wall = std::max({peak_wall, full.eta_pos[i], full.eta_neg[i]});
      o << fmt::format("{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", ag.time(i),
                       ag.values[i], pos[i], neg[i], full.eta_pos[i], full.eta_neg[i], full.base_shear[i],
                       pos2[i], neg2[i]);
    }
  });
  return {{"files", {rel}},
          {"probe_x_m", pl.inner},
          {"probe_x_outer_m", pl.outer},
          {"probe_inset_m", pl.wall - pl.inner},
          {"eta_probe_max_m", peak},
          {"eta_wall_max_m", peak_wall},
          {"window_start_s", w.start},
          {"window_s", w.duration},
          {"period_s", full.modes.at(0).period}};
}

json run_sph(Context& c, const Study& st, const StudyCase& k) {
  const auto& mo = c.upstream("motion/" + k.motion);
  const Window w = case_window(mo, st.solver);
  auto cfg = base_config(st.tank(k.tank).tank, k.fill, st.solver);
  cfg.excitation = solver::Excitation::from_record(load_motion(c, "motion/" + k.motion),
                                                   mo.at("label").get<std::string>());
  cfg.start = w.start;
  cfg.duration = w.duration;
  for (double t : st.solver.pressure_times)
    if (t <= w.duration) cfg.pressure_times.push_back(t);
  const std::string dir = "cases/" + k.id();
  if (shares_packing(st)) cfg.packing_state = c.out_dir() / packing_file(st, k.tank, k.fill);
  if (const std::string why = resolution_limit(cfg.tank.height - cfg.fill, cfg.smoothing_length(), cfg.dx);
      !why.empty())
    c.warn(why + ": the roof interacts with still water at this resolution");
  const auto s = run_solver(c, cfg, dir);
  json files = {dir + "/probes.csv", dir + "/run.json"};
  json profiles = json::array();
  for (const auto& p : s.pressure_profiles) {
    files.push_back(dir + "/" + p.filename().string());
    profiles.push_back(dir + "/" + p.filename().string());
  }
  const json model = json::parse(read_text_file(s.run_json)).at("model_tank");
  return {{"files", files},
          {"pressure_profiles", profiles},
          {"particles_fluid", s.particles.fluid},
          {"particles_boundary", s.particles.boundary},
          {"steps", s.steps},
          {"evaluations_per_step", cfg.rate_evaluations_per_step()},
          {"t_end_s", s.t_end},
          {"wall_s", s.wall_s},
          {"resumed", s.resumed},
          {"still_depth_m", model.at("still_depth_m")},
          {"freeboard_m", model.at("freeboard_m")},
          {"liquid_volume_m3", model.at("liquid_volume_m3")},
          {"h_m", cfg.smoothing_length()},
          {"eta_max_m", s.eta_max_m},
          {"eta_wall_max_m", s.eta_wall_max_m},
          {"roof_force_max_N", s.roof_force_max_N},
          {"ke_max_J_per_kg", s.ke_max_J_per_kg},
          {"window_start_s", w.start},
          {"window_s", w.duration}};
}

json run_compare(Context& c, const Study& st, const StudyCase& k) {
  const auto an = read_csv(c.out_dir() / c.upstream("analytic/" + k.id())["files"][0].get<std::string>());
  const auto sp = read_csv(c.out_dir() / ("cases/" + k.id() + "/probes.csv"));
  const json& sph = c.upstream("sph/" + k.id());
  // Over the simulated window: the analytic samples inside the SPH run's time span.
  std::vector<double> t, a_pos, a_neg;
  double an_max = 0, an_wall_max = 0;
  const auto& ts = sp.col("t_s");
  for (std::size_t i = 0; i < an.rows(); ++i)
    if (an.col("t_s")[i] <= ts.back() + 1e-9) {
      t.push_back(an.col("t_s")[i]);
      a_pos.push_back(an.col("eta_probe_pos_m")[i]);
      a_neg.push_back(an.col("eta_probe_neg_m")[i]);
      an_max = std::max({an_max, a_pos.back(), a_neg.back()});
      an_wall_max = std::max({an_wall_max, an.col("eta_wall_pos_m")[i], an.col("eta_wall_neg_m")[i]});
    }
  const auto s_pos = analysis::interp(ts, sp.col("eta_pos_m"), t);
  const auto s_neg = analysis::interp(ts, sp.col("eta_neg_m"), t);
  auto max_of = [&](std::initializer_list<const char*> names) {
    double m = 0;
    for (const char* n : names)
      for (double v : sp.col(n)) m = std::max(m, v);
    return m;
  };
  const double sph_max = max_of({"eta_pos_m", "eta_neg_m"});
  const double sph_wall_max = max_of({"eta_wall_pos_m", "eta_wall_neg_m"});
  const double roof_max = max_of({"roof_force_peak_N"});
  // The largest impulse of the roof over any window of one impact (whole output intervals).
  const double out_dt = st.solver.config.output_dt;
  const auto k_int = analysis::whole_intervals(analysis::kImpactWindow, out_dt);
  const double impulse = analysis::max_window_sum(sp.col("roof_impulse_Ns"), k_int);
  const double r_pos = analysis::pearson(s_pos, a_pos), r_neg = analysis::pearson(s_neg, a_neg);
  const double freeboard = sph.at("freeboard_m").get<double>(), h = sph.at("h_m").get<double>();
  json flags = json::array();
  if (const std::string why = resolution_limit(freeboard, h, st.solver.config.dx); !why.empty())
    flags.push_back({{"cell", "roof"}, {"why", why}});
  double outside = 0;  // liquid beyond the walls at any sample (docs/solver.md section 3)
  if (const auto hp = c.out_dir() / ("cases/" + k.id() + "/health.csv"); fs::exists(hp))
    for (double v : analysis::read_health(hp).outside) outside = std::max(outside, v);
  if (const std::string why = containment_limit(outside); !why.empty())
    for (const char* cell : {"amplitude", "roof"})
      flags.push_back({{"cell", cell}, {"why", k.id() + ": " + why}});
  if (sph_wall_max < 0.5 * st.solver.config.dx)
    flags.push_back({{"cell", "amplitude"},
                     {"why", fmt::format("not resolved at dx = {} m: amplitude {:.3f} m < dx/2",
                                         st.solver.config.dx, sph_wall_max)}});
  return {{"corr_pos", analysis::finite_or_null(r_pos)},
          {"corr_neg", analysis::finite_or_null(r_neg)},
          {"samples", t.size()},
          {"sph_eta_max_m", sph_max},
          {"analytic_eta_max_m", an_max},
          {"sph_eta_wall_max_m", sph_wall_max},
          {"analytic_eta_wall_max_m", an_wall_max},
          {"sph_roof_force_max_kN", roof_max / 1000},
          {"sph_roof_impulse_max_Ns", impulse},
          {"roof_impulse_window_s", static_cast<double>(k_int) * out_dt},
          {"freeboard_m", freeboard},
          {"two_h_m", 2 * h},
          {"outside_max", outside},
          {"flags", flags},
          {"window_s", t.empty() ? 0.0 : t.back()}};
}

}  // namespace

void add_case_tasks(TaskGraph& g, const StageEnv& env) {
  const Study st = env.study;
  const json sin = solver_inputs(st);
  for (const auto& k : study_cases(st)) {
    if (shares_packing(st)) add_packing_task(g, st, k.tank, k.fill);
    const json base = {{"tank", st.tank(k.tank).tank.spec()}, {"fill", k.fill}, {"motion", k.motion}};
    json ain = base;
    ain["analytic"] = {{"modes", st.analytic.modes}, {"damping", st.analytic.damping}};
    const auto& sc = st.solver.config;
    ain["probe"] = {{"dx", sc.dx},
                    {"coefh", sc.coefh},
                    {"dim", sc.dim},
                    {"inset_h", st.solver.probe_inset_h},
                    {"window", st.solver.window},
                    {"window_start", st.solver.window_start}};
    g.add({.id = "analytic/" + k.id(),
           .kind = "analytic",
           .deps = {"motion/" + k.motion},
           .inputs = ain,
           .version = "2",
           .run = [st, k](Context& c) { return run_analytic(c, st, k); }});
    json sph_in = base;
    sph_in["solver"] = sin;
    // Every field of the solver's configuration (defaults included), not only the study's keys.
    sph_in["config"] = base_config(st.tank(k.tank).tank, k.fill, st.solver).result_json();
    std::vector<std::string> sph_deps = {"motion/" + k.motion};
    if (shares_packing(st)) sph_deps.push_back(packing_id(st, k.tank, k.fill));
    g.add({.id = "sph/" + k.id(),
           .kind = "sph",
           .deps = sph_deps,
           .inputs = sph_in,
           .version = "2",
           .heavy = true,
           .run = [st, k](Context& c) { return run_sph(c, st, k); }});
    g.add({.id = "compare/" + k.id(),
           .kind = "compare",
           .deps = {"analytic/" + k.id(), "sph/" + k.id()},
           .inputs = {{"case", base}, {"dx", st.solver.config.dx}, {"output_dt", st.solver.config.output_dt}},
           .version = "3",
           .run = [st, k](Context& c) { return run_compare(c, st, k); }});
  }
}

}  // namespace slosh::pipeline::detail

namespace slosh::pipeline::detail {

json sph_plan(const Study& st) {
  json out = json::array();
  for (const auto& k : study_cases(st)) {
    auto cfg = base_config(st.tank(k.tank).tank, k.fill, st.solver);
    const auto n = solver::count_particles(cfg);
    // Time step estimate: dt ~ CFL h / c0 (docs/solver.md section 1; the force limit rarely binds at rest).
    const double dt = cfg.cfl * cfg.smoothing_length() / cfg.sound_speed();
    out.push_back(
        {{"case", k.id()},
         {"fluid", n.fluid},
         {"boundary", n.boundary},
         {"dt_estimate_s", dt},
         {"evaluations_per_step", cfg.rate_evaluations_per_step()},
         {"resolution_limit", resolution_limit(cfg.tank.height - cfg.fill, cfg.smoothing_length(), cfg.dx)}});
  }
  return out;
}

WorkEstimate heavy_work(const Study& st, const TaskGraph& g) {
  // Particle-steps: (liquid + wall particles) x duration / (CFL h / c0), as in sph_plan(), a Verlet step
  // counted as half a predictor-corrector one (one rate evaluation of two). The window of a whole-record
  // run is not known before the motions are processed: 20 s stands in for every case, so the estimate (and a
  // --shard assignment built on it) depends on the study alone.
  auto steps = [](const solver::SimulationConfig& c, double duration) {
    const auto n = solver::count_particles(c);
    return static_cast<double>(n.fluid + n.boundary) * duration /
           (c.cfl * c.smoothing_length() / c.sound_speed()) * (0.5 * c.rate_evaluations_per_step());
  };
  WorkEstimate w;
  const double window = st.solver.window > 0 ? st.solver.window : 20.0;
  for (const auto& k : study_cases(st))
    if (g.contains("sph/" + k.id()))
      w["sph/" + k.id()] = steps(base_config(st.tank(k.tank).tank, k.fill, st.solver), window);
  for (const auto& [tank, fill] : free_decay_runs(st)) {
    const auto id = free_decay_id(st, tank, fill);
    const auto c = free_decay_config(st, tank, fill);
    if (g.contains(id)) w[id] = steps(c, c.duration);
  }
  return w;
}

namespace {

/// The study key behind a solver field named in a SimulationConfig::validate() message ("coefh: ...").
std::string study_key(const std::string& field, bool free_decay) {
  if (field == "fill") return "fills.cases";
  if (field == "initial_tilt") return "periods.free_decay_amplitude";
  if (field == "duration") return free_decay ? "periods.free_decay_duration" : "solver.window";
  return "solver." + field;
}

void check_config(const Study& st, const solver::SimulationConfig& cfg, const std::string& what,
                  bool free_decay) {
  try {
    cfg.validate();
  } catch (const InputError& e) {
    const std::string msg = e.what();
    const auto colon = msg.find(": ");
    const std::string field = msg.substr(0, std::min(colon, msg.size()));
    const bool named = colon != std::string::npos &&
                       field.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos;
    if (!named) throw InputError(fmt::format("{}: {} ({})", st.file.filename().string(), msg, what));
    throw InputError(
        fmt::format("{}: {} ({})", st.at_key(study_key(field, free_decay)), msg.substr(colon + 2), what));
  }
}

}  // namespace

void preflight_sph(const Study& st) {
  for (const auto& k : study_cases(st))
    check_config(st, base_config(st.tank(k.tank).tank, k.fill, st.solver), "case " + k.id(), false);
  for (const auto& [tank, fill] : free_decay_runs(st))
    check_config(st, free_decay_config(st, tank, fill),
                 fmt::format("free decay of tank '{}' at {} m", tank, fill), true);
}

}  // namespace slosh::pipeline::detail
