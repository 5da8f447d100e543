// run_study(): parse, plan (graph, warnings, ETA), run on the LocalExecutor, summarise.
#include <unistd.h>

#include <cmath>
#include <thread>

#include <fmt/format.h>

#include "progress.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/pipeline.hpp"
#include "stages.hpp"

namespace slosh::pipeline {
namespace fs = std::filesystem;

// Measured SPH speed used for the ETA printed before a run: particle-steps per second per thread of the
// predictor-corrector step (2 rate evaluations) on the 2-core development machine, from `slosh study
// --preset quick` runs (see the issue note). The ETA scales it by the threads a case gets.
// Measured 2026-12-13 (single-precision pair loop, AVX-512) with `slosh simulate --threads 1`, 3 m box at
// 95 % fill: 1.0e6 at dx = 0.15 m (13 424 particles), 1.0e6 at dx = 0.17 m, 0.98e6 at dx = 0.2 m; bench/sph
// gives 0.9e6 at dx = 0.05 m.
constexpr double kParticleStepsPerSecondPerThread = 1.0e6;

fs::path bundled_study(const std::string& argv0) {
  std::vector<fs::path> tries = {fs::path(SLOSH_SOURCE_DATA_DIR) / "studies/paper.toml"};
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec && !argv0.empty()) exe = fs::absolute(argv0, ec);
  if (!exe.empty()) {
    const fs::path dir = exe.parent_path();
    tries.push_back(dir / "../../data/studies/paper.toml");      // build/app/slosh in the source tree
    tries.push_back(dir / "../share/slosh/studies/paper.toml");  // an installed prefix
    tries.push_back(dir / "data/studies/paper.toml");
  }
  for (const auto& p : tries)
    if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec);
  std::string where;
  for (const auto& p : tries) where += "\n  " + p.string();
  throw InputError("cannot find the bundled study data/studies/paper.toml; tried:" + where +
                   "\ngive a study FILE");
}

TaskGraph build_study_graph(const Study& study, const std::vector<fs::path>& records_dirs,
                            const fs::path& verify_json, int threads) {
  detail::StageEnv env{study, records_dirs, verify_json, threads};
  TaskGraph g;
  detail::add_motion_tasks(g, env);
  detail::add_period_tasks(g, env);
  detail::add_case_tasks(g, env);
  detail::add_table_tasks(g, env);
  detail::add_plot_tasks(g, env);
  detail::add_report_task(g, env);
  return g;
}

namespace {

/// Particle-steps per second per thread measured by earlier SPH tasks in this OUT's manifest (0 if none).
double measured_speed(const fs::path& manifest) {
  std::error_code ec;
  if (!fs::is_regular_file(manifest, ec)) return 0.0;
  double work = 0, thread_s = 0;
  try {
    const json m = json::parse(read_text_file(manifest));
    for (const auto& [id, t] : m.at("tasks").items()) {
      if (t.value("kind", "") != "sph" || t.value("status", "") != "done" || t.value("seconds", 0.0) <= 0)
        continue;
      const auto& o = t.at("outputs");
      if (o.value("resumed", false)) continue;
      work += static_cast<double>(o.value("particles_fluid", 0) + o.value("particles_boundary", 0)) *
              static_cast<double>(o.value("steps", 0));
      thread_s += t.value("seconds", 0.0) * t.value("threads", 1);
    }
  } catch (const std::exception&) {
    return 0.0;
  }
  return thread_s > 0 ? work / thread_s : 0.0;
}

void print_plan(const Study& st, const TaskGraph& g, int threads, int per_case, const fs::path& manifest) {
  const json plan = detail::sph_plan(st);
  double work = 0;
  std::size_t cases = 0, fluid_max = 0;
  for (const auto& p : plan) {
    if (!g.contains("sph/" + p["case"].get<std::string>())) continue;
    const double window = st.solver.window > 0 ? st.solver.window : 20.0;
    const double n = static_cast<double>(p["fluid"].get<std::size_t>() + p["boundary"].get<std::size_t>());
    work += n * window / p["dt_estimate_s"].get<double>();
    fluid_max = std::max(fluid_max, p["fluid"].get<std::size_t>());
    ++cases;
  }
  const double measured = measured_speed(manifest);
  const double per_thread = measured > 0 ? measured : kParticleStepsPerSecondPerThread;
  const double speed = per_thread * threads;
  std::fprintf(
      stderr,
      "slosh study: %s, preset %s: %zu tasks, %zu SPH cases (dx = %g m, up to %zu liquid particles), "
      "%d threads (%d per SPH case)\n",
      st.name.c_str(), st.preset.c_str(), g.size(), cases, st.solver.dx, fluid_max, threads, per_case);
  if (cases)
    std::fprintf(
        stderr,
        "  estimated SPH work %.3g particle-steps: ETA %s for all cases at %.2g particle-steps/s per thread "
        "(%s; before reuse of finished cases)\n",
        work, detail::format_duration(work / speed).c_str(), per_thread,
        measured > 0 ? "measured by the earlier SPH runs in this OUT" : "the built-in estimate");
}

void print_summary(const RunSummary& s, const fs::path& out, bool quiet) {
  std::size_t ran = s.count(TaskStatus::Done), reused = s.count(TaskStatus::Reused);
  std::fprintf(stderr,
               "slosh study: %zu tasks: %zu done, %zu reused, %zu failed, %zu skipped, %zu cancelled in %s\n",
               s.tasks.size(), ran, reused, s.count(TaskStatus::Failed), s.count(TaskStatus::Skipped),
               s.count(TaskStatus::Cancelled), detail::format_duration(s.seconds).c_str());
  for (const auto& t : s.tasks)
    if (t.status == TaskStatus::Failed ||
        (!quiet && t.status == TaskStatus::Cancelled && t.error.rfind("not started", 0) != 0))
      std::fprintf(stderr, "  %s %s: %s\n", to_string(t.status).c_str(), t.id.c_str(), t.error.c_str());
  // The report this run wrote, if any (none when interrupted before it, or outside --only).
  for (const auto& t : s.tasks) {
    if (t.id != "report" || !succeeded(t.status) || !t.outputs.contains("files")) continue;
    const fs::path written = out / t.outputs["files"][0].get<std::string>();
    if (t.outputs.value("beside", false))
      std::fprintf(stderr, "  report: %s (incomplete; the last complete one, %s, is kept)\n",
                   written.string().c_str(), (out / "report.html").string().c_str());
    else
      std::fprintf(stderr, "  report: %s\n", written.string().c_str());
  }
}

}  // namespace

int run_study(const StudyRunOptions& o) {
  const fs::path file = o.study_file.empty() ? bundled_study(o.argv0) : o.study_file;
  // The bundled study's [solver] section is the paper's settings; it runs with the default preset as if
  // --preset quick were given (README), so that `slosh study` takes half an hour, not days.
  std::optional<std::string> preset = o.preset;
  if (!preset && o.study_file.empty()) preset = kDefaultPreset;
  const Study st = parse_study(file, {.preset = preset, .overrides = o.overrides});
  const int threads =
      o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int slots = std::min(st.solver.concurrent_cases, threads);
  const fs::path verify = o.verify_json.empty() ? o.out_dir / "verify.json" : o.verify_json;
  TaskGraph g = build_study_graph(st, o.records_dirs, verify, threads);
  detail::preflight_motions({st, o.records_dirs, verify, threads});
  detail::preflight_sph(st);
  if (!o.only.empty()) {
    g = g.select(o.only);
    if (g.size() == 0) throw InputError(fmt::format("--only '{}' matches no task", o.only));
  }
  // Fallbacks are announced before anything runs (and again, in the tables and the report).
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.task(i).kind == "motion" && g.task(i).inputs.value("fallback", false))
      std::fprintf(stderr,
                   "slosh: WARNING: %s: record file not found; using its SYNTHETIC FALLBACK (marked in the "
                   "manifest, tables and report). Give --records DIR to use the real record.\n",
                   g.task(i).id.c_str());
  if (!o.quiet || o.dry_run) print_plan(st, g, threads, threads / slots, o.out_dir / "manifest.json");
  if (o.dry_run) {
    for (std::size_t i : g.topological_order()) std::printf("%s\n", g.task(i).id.c_str());
    return 0;
  }
  detail::TerminalProgress progress(o.quiet, ::isatty(2) ? 5.0 : 30.0);
  LocalExecutor ex({.threads = threads, .heavy_slots = slots, .heavy_threads = std::max(1, threads / slots)});
  RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.force = o.force;
  ro.cancel = o.cancel;
  ro.progress = &progress;
  ro.meta = {{"study", file.string()},
             {"preset", st.preset},
             {"overrides", o.overrides},
             {"records_dirs", json::array()},
             {"threads", threads},
             {"versions", {{"slosh", SLOSH_VERSION}, {"manifest", 1}}},
             {"settings", st.settings_json()}};
  for (const auto& d : o.records_dirs) ro.meta["records_dirs"].push_back(d.string());
  const RunSummary s = run_graph(g, ex, ro);
  print_summary(s, o.out_dir, o.quiet);
  if (o.cancel && o.cancel->load()) return 130;
  return s.ok() ? 0 : 1;
}

}  // namespace slosh::pipeline
