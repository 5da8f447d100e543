// Running the catalogue on the DAG runner (dag.hpp): one task per SPH simulation, one per case.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/dag.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::pipeline::verify {
namespace fs = std::filesystem;

const SimRun& CaseEnv::sim(const std::string& id) const {
  const auto it = sims.find(id);
  if (it == sims.end())
    throw std::runtime_error(fmt::format("verify: simulation '{}' was not requested", id));
  return it->second;
}

fs::path default_shared_dir() {
  if (const char* env = std::getenv("SLOSH_SHARED_DIR"); env && *env) return env;
  // The ../shared next to the source tree (the root CMakeLists' SLOSH_SHARED_DIR default).
  return fs::path(SLOSH_SOURCE_DATA_DIR).parent_path().parent_path() / "shared";
}

namespace {

/// Prints one line per task start/finish to stderr (unless quiet); warnings always.
class Printer final : public ProgressSink {
 public:
  explicit Printer(bool quiet) : quiet_(quiet) {}
  void task_started(const std::string& id, const std::string&) override {
    if (quiet_) return;
    std::lock_guard lk(mu_);
    std::fprintf(stderr, "verify: started  %s\n", id.c_str());
  }
  void task_finished(const std::string& id, TaskStatus s, double seconds, const std::string& error) override {
    if (quiet_ && s != TaskStatus::Failed) return;
    std::lock_guard lk(mu_);
    std::fprintf(stderr, "verify: %-7s  %s (%.1f s)%s%s\n", to_string(s).c_str(), id.c_str(), seconds,
                 error.empty() ? "" : ": ", error.c_str());
  }
  void warning(const std::string& id, const std::string& message) override {
    std::lock_guard lk(mu_);
    std::fprintf(stderr, "verify: warning: %s: %s\n", id.c_str(), message.c_str());
  }

 private:
  bool quiet_;
  std::mutex mu_;
};

/// Identifies the code under test: the running binary's content hash. A rebuilt slosh never reuses the
/// stamps of an older build (reuse only saves rerunning unchanged cases with the same binary).
std::string build_id() {
  const auto h = file_fnv1a64_hex("/proc/self/exe");
  return h ? *h : "unknown";
}

std::string sim_task(const std::string& id) { return "sim/" + id; }
std::string case_task(const std::string& id) { return "case/" + id; }

json sim_output(const fs::path& out_dir, const std::string& id, const solver::RunSummary& s) {
  const std::string rel = "runs/" + id + "/";
  json files = json::array({rel + "probes.csv", rel + "run.json"});
  if (fs::exists(out_dir / (rel + "health.csv"))) files.push_back(rel + "health.csv");
  return {{"files", files},
          {"dir", rel},
          {"wall_s", s.wall_s},
          {"steps", s.steps},
          {"fluid", s.particles.fluid},
          {"boundary", s.particles.boundary}};
}

/// The task of one simulation: a heavy task on its slot's threads, or for a whole-budget run
/// (SimRequest::whole_budget) a light task, chained after the heavy work, on `threads` threads.
Task make_sim_task(const SimRequest& req, const fs::path& out_dir, const std::string& build, int threads) {
  Task t;
  t.id = sim_task(req.id);
  t.kind = "verify-sim";
  t.heavy = !req.whole_budget;
  t.inputs = {{"build", build}, {"config", sim_config_json(req.config)}};
  t.run = [req, out_dir, threads, build](Context& ctx) {
    solver::SimulationConfig cfg = req.config;
    cfg.out_dir = out_dir / "runs" / req.id;
    cfg.threads = req.whole_budget ? std::max(ctx.threads(), threads) : ctx.threads();
    cfg.quiet = true;
    // Whole-budget simulations of one tank, fill, resolution and physics relax once (the full level's three
    // at dx 0.1 m in the study's box: 54 770 iterations each): the first writes the state, the others read
    // it, and a run from it is bitwise the run that relaxed itself (tests/solver/test_relaxed.cpp). Only
    // those: they run one after another, where two slot runs side by side would write one file at once.
    // The binary's id in the name makes a rebuilt slosh relax anew.
    if (req.whole_budget && cfg.packing == "relaxed" && cfg.initial_tilt == 0.0 && cfg.packing_state.empty())
      cfg.packing_state = out_dir / "packing" / (fnv1a64_hex(build + solver::packing_key(cfg)) + ".bin");
    std::error_code ec;
    fs::remove_all(cfg.out_dir, ec);  // a fresh run: no stale probes or checkpoint of other inputs
    const auto summary =
        solver::run_simulation(cfg, [&](const solver::Progress& p) { ctx.progress(p.t, p.duration); });
    return sim_output(out_dir, req.id, summary);
  };
  return t;
}

SimRun load_sim(const SimRequest& req, const fs::path& out_dir, const json& upstream) {
  SimRun r;
  r.id = req.id;
  r.config = req.config;
  r.dir = out_dir / "runs" / req.id;
  r.config.out_dir = r.dir;
  r.probes = read_probes(r.dir / "probes.csv");
  if (fs::exists(r.dir / "health.csv")) r.health = read_health(r.dir / "health.csv");
  r.run_json = json::parse(read_text_file(r.dir / "run.json"));
  r.wall_s = upstream.value("wall_s", 0.0);
  return r;
}

json case_json_rows(const std::vector<Row>& rows) {
  json a = json::array();
  for (const auto& r : rows) a.push_back(row_fields(r));
  return a;
}

Task make_case_task(const Case& c, const VerifyOptions& o, const fs::path& shared, const std::string& build) {
  Task t;
  t.id = case_task(c.id);
  t.kind = "verify-case";
  t.heavy = c.heavy;
  json sims = json::array();
  for (const auto& s : c.sims) {
    t.deps.push_back(sim_task(s.id));
    sims.push_back(s.id);
  }
  t.inputs = {{"build", build}, {"level", to_string(o.level)}, {"settings", c.settings},
              {"sims", sims},   {"shared", shared.string()},   {"plots", o.plots}};
  t.run = [c, o, shared](Context& ctx) {
    CaseEnv env;
    env.level = o.level;
    env.shared_dir = shared;
    env.work_dir = o.out_dir / "cases" / c.id;
    // Exclusive cases (run alone, after the heavy work) may use the whole budget (with_threads inside).
    env.threads = c.exclusive ? std::max(ctx.threads(), o.threads) : ctx.threads();
    env.cancel = ctx.cancel_flag();
    std::error_code ec;
    fs::remove_all(env.work_dir, ec);
    fs::create_directories(env.work_dir);
    for (const auto& s : c.sims) env.sims.emplace(s.id, load_sim(s, o.out_dir, ctx.upstream(sim_task(s.id))));
    CaseOutput out = c.run(env);
    json res = {{"rows", case_json_rows(out.rows)},
                {"settings", out.settings},
                {"notes", out.notes},
                {"plot", ""},
                {"files", json::array()}};
    if (out.figure && o.plots) {
      const std::string rel = "plots/" + c.id + ".png";
      try {
        plot::write_png(*out.figure, o.out_dir / rel);
        res["plot"] = rel;
        res["files"].push_back(rel);
      } catch (const std::exception& e) {
        res["notes"].push_back(std::string("plot not written: ") + e.what());
      }
    }
    return res;
  };
  return t;
}

std::vector<Row> rows_from(const json& a, const std::string& case_id) {
  std::vector<Row> rows;
  for (const auto& j : a) {
    Row r = row_from_fields(j);
    r.case_id = case_id;
    r.status = judge(r);  // judged here, from the numbers, whatever the case thought
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string missing_shared(const Case& c, const fs::path& shared) {
  for (const auto& f : c.shared_files)
    if (!fs::exists(shared / f)) return (shared / f).string();
  return "";
}

CaseResult collect(const Case& c, const RunSummary& s) {
  CaseResult r;
  r.id = c.id;
  r.group = c.group;
  r.title = c.title;
  r.settings = c.settings;
  const TaskResult& t = s.at(case_task(c.id));
  r.seconds = t.seconds;
  for (const auto& sim : c.sims) r.seconds += s.at(sim_task(sim.id)).seconds;
  if (succeeded(t.status)) {
    r.rows = rows_from(t.outputs.value("rows", json::array()), c.id);
    if (!t.outputs.value("settings", json::object()).empty()) r.settings = t.outputs["settings"];
    r.notes = t.outputs.value("notes", std::vector<std::string>{});
    r.plot = t.outputs.value("plot", "");
    if (t.status == TaskStatus::Reused)
      r.notes.push_back("reused from an earlier run of the same binary (--force reruns)");
  } else if (t.status == TaskStatus::Skipped) {
    // A dependency (simulation) failed: the case failed with its error, it was not "skipped".
    for (const auto& sim : c.sims) {
      const TaskResult& st = s.at(sim_task(sim.id));
      if (!succeeded(st.status))
        r.error = fmt::format("simulation {} {}: {}", sim.id, to_string(st.status), st.error);
    }
  } else {
    r.error = t.error.empty() ? to_string(t.status) : t.error;
  }
  r.status = case_status(r.rows, r.error);
  return r;
}

/// Adds the case's simulations not yet in the graph; whole-budget ones go to `whole` (added later, chained).
void add_sims(TaskGraph& g, const Case& c, const fs::path& out, const std::string& build, int threads,
              std::map<std::string, json>& seen, std::vector<Task>& whole) {
  for (const auto& s : c.sims) {
    json cfg = sim_config_json(s.config);
    cfg["whole_budget"] = s.whole_budget;  // how it is scheduled must agree too
    if (auto it = seen.find(s.id); it != seen.end()) {
      if (it->second != cfg)
        throw std::logic_error("verify: two cases define simulation '" + s.id + "' differently");
      continue;
    }
    seen[s.id] = cfg;
    if (s.whole_budget)
      whole.push_back(make_sim_task(s, out, build, threads));
    else
      g.add(make_sim_task(s, out, build, threads));
  }
}

/// Adds t after every task in `after` (and then appends it there): a chain behind the heavy work.
void add_chained(TaskGraph& g, Task t, std::vector<std::string>& after) {
  for (const auto& id : after)
    if (id != t.id && std::find(t.deps.begin(), t.deps.end(), id) == t.deps.end()) t.deps.push_back(id);
  after.push_back(t.id);
  t.runs_after_failure = true;  // a failed simulation elsewhere must not skip it
  g.add(std::move(t));
}

}  // namespace

VerifyReport run_cases(const std::vector<Case>& cases, const VerifyOptions& o) {
  const fs::path shared = o.shared_dir.empty() ? default_shared_dir() : o.shared_dir;
  const std::string build = build_id();
  VerifyReport rep;
  rep.level = o.level;
  rep.only = o.only;
  rep.created = utc_now();
  rep.shared_dir = shared;
  rep.shared_present = fs::is_directory(shared);
  const int threads =
      o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  rep.threads = threads;
  VerifyOptions oo = o;
  oo.threads = threads;

  TaskGraph g;
  std::map<std::string, json> seen;
  std::map<std::string, std::string> skipped;
  std::size_t heavy = 0;
  std::vector<std::string> heavy_ids;  // what exclusive cases wait for
  std::vector<const Case*> exclusive;
  std::vector<Task> whole;  // whole-budget simulations
  for (const auto& c : cases) {
    if (const auto m = missing_shared(c, shared); !m.empty()) {
      skipped[c.id] = "skipped: " + m + " not found (set SLOSH_SHARED_DIR or --shared)";
      continue;
    }
    add_sims(g, c, o.out_dir, build, threads, seen, whole);
    for (const auto& s : c.sims)
      if (!s.whole_budget) heavy_ids.push_back(sim_task(s.id));
    heavy += c.sims.size() + (c.heavy ? 1 : 0);
    if (c.exclusive) {
      exclusive.push_back(&c);
      continue;
    }
    g.add(make_case_task(c, oo, shared, build));
    if (c.heavy) heavy_ids.push_back(case_task(c.id));
  }
  // In a chain after all other heavy work: the whole-budget simulations, then the exclusive cases.
  for (auto& t : whole) add_chained(g, std::move(t), heavy_ids);
  for (const Case* c : exclusive) add_chained(g, make_case_task(*c, oo, shared, build), heavy_ids);
  // SPH runs are single-threaded tasks side by side (more throughput than one run on all cores for these
  // small particle counts); with fewer runs than cores each gets a share.
  LocalExecutorOptions eo;
  eo.threads = threads;
  eo.heavy_slots =
      std::max<int>(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(heavy, 1))));
  eo.heavy_threads = std::max(1, threads / eo.heavy_slots);
  LocalExecutor ex(eo);
  Printer printer(o.quiet);
  RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.force = o.force;
  ro.progress = &printer;
  ro.meta = {{"command", "slosh verify"}, {"level", to_string(o.level)}, {"build", build}};
  const RunSummary summary = run_graph(g, ex, ro);
  rep.seconds = summary.seconds;
  for (const auto& c : cases) {
    if (auto it = skipped.find(c.id); it != skipped.end()) {
      CaseResult r;
      r.id = c.id, r.group = c.group, r.title = c.title, r.settings = c.settings;
      r.status = Status::Skipped;
      r.error = it->second;
      rep.cases.push_back(std::move(r));
      continue;
    }
    rep.cases.push_back(collect(c, summary));
  }
  write_text_atomic(o.out_dir / "verify.json", to_json(rep).dump(1) + "\n");
  write_text_atomic(o.out_dir / "verify.html", to_html(rep, o.out_dir));
  return rep;
}

bool matches_only(const std::string& id, const std::string& pattern) {
  if (pattern.empty()) return true;
  std::size_t start = 0;
  while (start <= pattern.size()) {
    std::size_t end = pattern.find(',', start);
    if (end == std::string::npos) end = pattern.size();
    const std::string p = pattern.substr(start, end - start);
    if (!p.empty()) {
      if (analysis::id_matches(p, id)) return true;
    }
    start = end + 1;
  }
  return false;
}

std::string to_string(DataFilter f) {
  switch (f) {
    case DataFilter::Any:
      return "any";
    case DataFilter::None:
      return "none";
    case DataFilter::Shared:
      return "shared";
  }
  return "?";
}

DataFilter parse_data_filter(const std::string& s) {
  for (auto f : {DataFilter::Any, DataFilter::None, DataFilter::Shared})
    if (s == to_string(f)) return f;
  throw InputError(fmt::format("--data '{}': any, none or shared", s));
}

std::vector<Case> select_cases(const VerifyOptions& o) {
  std::vector<Case> selected;
  for (auto& c : catalogue(o.level, o.shared_dir)) {
    const bool needs = !c.shared_files.empty();
    if (o.data == DataFilter::None && needs) continue;
    if (o.data == DataFilter::Shared && !needs) continue;
    if (matches_only(c.id, o.only)) selected.push_back(std::move(c));
  }
  return selected;
}

VerifyReport run_verify(const VerifyOptions& o) {
  const std::vector<Case> selected = select_cases(o);
  if (selected.empty())
    throw InputError(
        fmt::format("--only '{}' --data {}: no verification case matches", o.only, to_string(o.data)));
  return run_cases(selected, o);
}

std::vector<Case> catalogue(Level level, const fs::path& shared) {
  std::vector<Case> all;
  const fs::path sh = shared.empty() ? default_shared_dir() : shared;
  for (auto&& group : {spectra_cases(level), analytic_cases(level), sph_cases(level), kobe_cases(level, sh),
                       roof_cases(level, sh)})
    for (auto& c : group) all.push_back(c);
  std::set<std::string> ids;
  for (const auto& c : all)
    if (!ids.insert(c.id).second) throw std::logic_error("verify: duplicate case id " + c.id);
  return all;
}

}  // namespace slosh::pipeline::verify
