// run_study(): parse, plan (graph, warnings, ETA), run on the LocalExecutor (or over MPI ranks, or one
// --shard of a job array), summarise.
#include <unistd.h>

#include <cmath>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "distribute.hpp"
#include "progress.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/mpi.hpp"
#include "slosh/pipeline/pipeline.hpp"
#include "stages.hpp"

namespace slosh::pipeline {
namespace fs = std::filesystem;

// Measured SPH speed used for the ETA printed before a run: particle-steps per second per thread of the
// predictor-corrector step (2 rate evaluations; a Verlet step counts as half of one) on the 2-core
// development machine (below). The ETA scales it by the threads a case gets.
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
              static_cast<double>(o.value("steps", 0)) * 0.5 * o.value("evaluations_per_step", 2);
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
    work += n * window / p["dt_estimate_s"].get<double>() * 0.5 * p["evaluations_per_step"].get<int>();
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
      st.name.c_str(), st.preset.c_str(), g.size(), cases, st.solver.config.dx, fluid_max, threads, per_case);
  if (cases)
    std::fprintf(
        stderr,
        "  estimated SPH work %.3g particle-steps: ETA %s for all cases at %.2g particle-steps/s per thread "
        "(%s; before reuse of finished cases)\n",
        work, detail::format_duration(work / speed).c_str(), per_thread,
        measured > 0 ? "measured by the earlier SPH runs in this OUT" : "the built-in estimate");
}

/// A freeboard below 2h is announced before anything runs, once per tank and fill (and flagged again in
/// Table 3 and the report).
void warn_resolution(const Study& st, const TaskGraph& g) {
  std::set<std::string> seen;
  for (const auto& p : detail::sph_plan(st)) {
    const std::string id = p["case"].get<std::string>(), why = p["resolution_limit"].get<std::string>();
    const std::string tank_fill = id.substr(0, id.rfind('-'));
    if (why.empty() || !g.contains("sph/" + id) || !seen.insert(tank_fill).second) continue;
    std::fprintf(stderr,
                 "slosh: WARNING: cases %s-*: %s: the roof interacts with still water at this resolution "
                 "(Table 3 and the report flag these cells)\n",
                 tank_fill.c_str(), why.c_str());
  }
}

void print_summary(const RunSummary& s, const fs::path& out, bool quiet, bool report) {
  std::size_t ran = s.count(TaskStatus::Done), reused = s.count(TaskStatus::Reused);
  std::fprintf(stderr,
               "slosh study: %zu tasks: %zu done, %zu reused, %zu failed, %zu skipped, %zu cancelled in %s\n",
               s.tasks.size(), ran, reused, s.count(TaskStatus::Failed), s.count(TaskStatus::Skipped),
               s.count(TaskStatus::Cancelled), detail::format_duration(s.seconds).c_str());
  for (const auto& t : s.tasks)
    if (t.status == TaskStatus::Failed ||
        (!quiet && t.status == TaskStatus::Cancelled && t.error.rfind("not started", 0) != 0))
      std::fprintf(stderr, "  %s %s: %s\n", to_string(t.status).c_str(), t.id.c_str(), t.error.c_str());
  if (!report) return;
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

/// The study, its graph (after --only and --shard) and this process's threads: what every MPI rank builds.
struct Prepared {
  fs::path file;
  fs::path verify;  ///< the verification results the report reads
  Study st;
  int threads = 1;
  TaskGraph g;
  detail::Shard shard;
  WorkEstimate work;  ///< of the heavy tasks in g
  bool empty_shard = false;
};

Prepared prepare(const StudyRunOptions& o) {
  Prepared p;
  p.file = o.study_file.empty() ? bundled_study(o.argv0) : o.study_file;
  // The bundled study's [solver] section is the paper's settings; it runs with the default preset as if
  // --preset quick were given (README), so that `slosh study` takes half an hour, not days.
  std::optional<std::string> preset = o.preset;
  if (!preset && o.study_file.empty()) preset = kDefaultPreset;
  p.st = parse_study(p.file, {.preset = preset, .overrides = o.overrides});
  // Under MPI: rank 0 (light tasks) shares its host's cores with every rank there; the SPH ranks share
  // them among themselves.
  const int sharing = !o.mpi ? 1 : o.mpi->rank() == 0 ? o.mpi->ranks_on_host() : o.mpi->workers_on_host();
  p.threads = detail::default_threads(o.threads, sharing);
  p.verify = o.verify_json.empty() ? o.out_dir / "verify.json" : o.verify_json;
  p.g = build_study_graph(p.st, o.records_dirs, p.verify, p.threads);
  if (!o.only.empty()) {
    p.g = p.g.select(o.only);
    if (p.g.size() == 0) throw InputError(fmt::format("--only '{}' matches no task", o.only));
  }
  const bool worker = o.mpi && o.mpi->rank() != 0;
  if (!worker) {  // bad settings and records named before any estimate or task uses them
    detail::preflight_motions({p.st, o.records_dirs, p.verify, p.threads});
    detail::preflight_sph(p.st);
    p.work = detail::heavy_work(p.st, p.g);
  }
  if (!o.shard.empty()) {
    p.shard = detail::parse_shard(o.shard);
    const auto ids = detail::shard_tasks(p.work, p.shard);
    p.empty_shard = ids.empty();
    p.g = p.g.select_ids(ids);
    WorkEstimate mine;
    for (const auto& id : ids) mine[id] = p.work.at(id);
    p.work = mine;
  }
  return p;
}

RunOptions run_options(const StudyRunOptions& o, const Prepared& p, ProgressSink& progress) {
  RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.force = o.force;
  ro.cancel = o.cancel;
  ro.progress = &progress;
  ro.ran_on = detail::shard_ran_on(p.shard);
  if (p.shard.n > 0) ro.manifest_name = detail::shard_manifest(p.shard);
  ro.meta = {{"study", p.file.string()},
             {"preset", p.st.preset},
             {"overrides", o.overrides},
             {"records_dirs", json::array()},
             {"threads", p.threads},
             {"versions", {{"slosh", SLOSH_VERSION}, {"manifest", 1}}},
             {"settings", p.st.settings_json()}};
  for (const auto& d : o.records_dirs) ro.meta["records_dirs"].push_back(d.string());
  if (p.shard.n > 0) ro.meta["shard"] = p.shard.label();
  return ro;
}

}  // namespace

int run_study(const StudyRunOptions& o) {
  if (o.mpi && o.mpi->rank() != 0)
    return detail::run_study_worker(o, [&](int& threads) {
      Prepared p = prepare(o);
      threads = p.threads;
      return p.g;
    });
  Prepared p = prepare(o);
  const Study& st = p.st;
  const int threads = p.threads;
  TaskGraph& g = p.g;
  if (o.plan_shares > 0) {
    detail::print_shares(p.work, o.plan_shares, threads, kParticleStepsPerSecondPerThread, stdout);
    return 0;
  }
  if (p.empty_shard) {
    std::fprintf(stderr, "slosh study: shard %s has no heavy task (fewer tasks than shards): nothing to do\n",
                 p.shard.label().c_str());
    return 0;
  }
  const int slots = std::min(st.solver.concurrent_cases, threads);
  // Fallbacks are announced before anything runs (and again, in the tables and the report).
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.task(i).kind == "motion" && g.task(i).inputs.value("fallback", false))
      std::fprintf(stderr,
                   "slosh: WARNING: %s: record file not found; using its SYNTHETIC FALLBACK (marked in the "
                   "manifest, tables and report). Give --records DIR to use the real record.\n",
                   g.task(i).id.c_str());
  warn_resolution(st, g);
  if ((!o.quiet || o.dry_run) && !o.mpi)  // under MPI, rank 0 prints its estimate once the ranks report
    print_plan(st, g, threads, threads / slots, o.out_dir / "manifest.json");
  if (o.dry_run) {
    for (std::size_t i : g.topological_order()) std::printf("%s\n", g.task(i).id.c_str());
    return 0;
  }
  detail::TerminalProgress progress(o.quiet, ::isatty(2) ? 5.0 : 30.0);
  RunOptions ro = run_options(o, p, progress);
  const double per_task_spu = 1.0 / (kParticleStepsPerSecondPerThread * std::max(1, threads / slots));
  RunSummary s;
  if (o.mpi) {
    s = detail::run_study_rank0(o, g, p.work, threads, ro, progress, kParticleStepsPerSecondPerThread);
  } else {
    progress.set_plan(p.work, slots, per_task_spu);
    LocalExecutor ex(
        {.threads = threads, .heavy_slots = slots, .heavy_threads = std::max(1, threads / slots)});
    s = run_graph(g, ex, ro);
  }
  if (p.shard.n > 0) detail::print_shard_note(p.shard, s);
  print_summary(s, o.out_dir, o.quiet, p.shard.n == 0);
  if (o.cancel && o.cancel->load()) return 130;
  return s.ok() ? 0 : 1;
}

}  // namespace slosh::pipeline
