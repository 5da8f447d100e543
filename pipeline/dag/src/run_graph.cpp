// run_graph(): hashing, reuse through per-task stamps, failure propagation, manifest; LocalExecutor.
#include <tbb/flow_graph.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "claim.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/dag.hpp"

namespace slosh::pipeline {
namespace fs = std::filesystem;

namespace {

class NullSink final : public ProgressSink {};

// "sph/box-67-kobe" -> "sph%2Fbox-67-kobe": file-name safe and collision free.
std::string stamp_name(const std::string& id) {
  std::string out;
  for (unsigned char c : id) {
    if (std::isalnum(c) || c == '-' || c == '_' || c == '.')
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out + ".json";
}

// Digest of a finished task's outputs: the outputs JSON plus each listed file's size and content hash.
json describe_files(const fs::path& out_dir, const json& outputs, std::string& missing) {
  json files = json::object();
  if (!outputs.is_object() || !outputs.contains("files")) return files;
  for (const auto& f : outputs.at("files")) {
    const fs::path p = out_dir / f.get<std::string>();
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      missing = f.get<std::string>();
      return files;
    }
    files[f.get<std::string>()] = {{"size", fs::file_size(p, ec)},
                                   {"fnv1a64", file_fnv1a64_hex(p).value_or("")}};
  }
  return files;
}

std::optional<json> read_json(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return std::nullopt;
  try {
    return json::parse(read_text_file(p));
  } catch (const std::exception&) {
    return std::nullopt;  // a torn or foreign file is treated as absent: the task reruns
  }
}

// A stamp is reusable if its hash matches, it finished, and every file still has its recorded size.
bool reusable(const json& stamp, const std::string& hash, const fs::path& out_dir) {
  if (stamp.value("input_hash", "") != hash || stamp.value("status", "") != "done") return false;
  const json files = stamp.value("files", json::object());
  for (const auto& [rel, info] : files.items()) {
    std::error_code ec;
    const fs::path p = out_dir / rel;
    if (!fs::is_regular_file(p, ec) || fs::file_size(p, ec) != info.value("size", std::uintmax_t{0}))
      return false;
  }
  return true;
}

// The stamp's outputs are good (not from a degraded run) and its files still have their recorded sizes.
bool intact_good(const std::optional<json>& stamp, const fs::path& out_dir) {
  if (!stamp || stamp->value("status", "") != "done") return false;
  if (stamp->value("outputs", json::object()).value("degraded", false)) return false;
  return reusable(*stamp, stamp->value("input_hash", ""), out_dir);
}

json result_json(const TaskResult& r, const std::string& digest, const json& files) {
  return {{"id", r.id},
          {"kind", r.kind},
          {"input_hash", r.input_hash},
          {"status", to_string(r.status)},
          {"error", r.error},
          {"start", r.start},
          {"end", r.end},
          {"seconds", r.seconds},
          {"threads", r.threads},
          {"ran_on", r.ran_on},
          {"outputs", r.outputs},
          {"output_digest", digest},
          {"files", files}};
}

// The inverse of result_json() for the fields a stamp or a remote entry carries.
void result_from_json(const json& e, TaskResult& r, std::string& digest, json& files) {
  r.status = parse_task_status(e.value("status", "failed"));
  r.error = e.value("error", "");
  r.outputs = e.value("outputs", json::object());
  r.start = e.value("start", "");
  r.end = e.value("end", "");
  r.seconds = e.value("seconds", 0.0);
  r.threads = e.value("threads", r.threads);
  r.ran_on = e.value("ran_on", json::object());
  digest = e.value("output_digest", "");
  files = e.value("files", json::object());
}

json placement(const RunOptions& o) {
  json where = detail::this_process();
  if (o.ran_on.is_object()) where.update(o.ran_on);
  return where;
}

using DepStates = std::map<std::string, std::pair<TaskStatus, std::string>>;

// Runs task i's body here; fills res (status, outputs, error, times, ran_on), the digest and the files.
// A degraded run (a dependency failed) marks its outputs; one that runs beside intact good outputs writes
// its files as NAME.partial.EXT, so the good ones stay.
struct RunMode {
  bool degraded = false;
  bool beside = false;
};

void run_body(const TaskGraph& g, std::size_t i, const RunOptions& o, ProgressSink& sink, int threads,
              const std::map<std::string, json>& dep_out, const DepStates& dep_state, TaskResult& res,
              std::string& digest, json& files, RunMode mode = {}) {
  const Task& t = g.task(i);
  res.start = utc_now();
  res.threads = threads;
  res.ran_on = placement(o);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    Context ctx(g, i, o, sink, res.input_hash, threads, &dep_out, &dep_state, mode.beside);
    res.outputs = t.run(ctx);
    if (!res.outputs.is_object()) res.outputs = json{{"value", res.outputs}};
    if (mode.degraded) res.outputs["degraded"] = true;
    if (mode.beside) {
      res.outputs["beside"] = true;
      if (res.outputs.contains("files"))
        for (auto& f : res.outputs["files"]) f = partial_name(f.get<std::string>());
    }
    std::string missing;
    files = describe_files(o.out_dir, res.outputs, missing);
    if (!missing.empty()) throw std::runtime_error("declared output '" + missing + "' was not written");
    res.status = TaskStatus::Done;
    digest = fnv1a64_hex(canonical({{"outputs", res.outputs}, {"files", files}}));
  } catch (const CancelledError& e) {
    res.status = TaskStatus::Cancelled;
    res.error = e.what();
  } catch (const std::exception& e) {
    res.status = TaskStatus::Failed;
    res.error = e.what();
  } catch (...) {
    res.status = TaskStatus::Failed;
    res.error = "unknown exception";
  }
  if (res.status != TaskStatus::Done) res.outputs = json::object();
  res.end = utc_now();
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

class GraphRun {
 public:
  GraphRun(const TaskGraph& g, Executor& ex, const RunOptions& o)
      : g_(g),
        ex_(ex),
        o_(o),
        sink_(o.progress ? *o.progress : null_),
        results_(g.size()),
        digests_(g.size()) {
    for (std::size_t i = 0; i < g.size(); ++i) {
      results_[i].id = g.task(i).id;
      results_[i].kind = g.task(i).kind;
    }
    if (auto m = read_json(o.out_dir / o.manifest_name);
        m && m->contains("tasks") && (*m)["tasks"].is_object())
      manifest_tasks_ = (*m)["tasks"];  // entries of tasks outside this graph are kept (--only runs)
    fs::create_directories(o.out_dir / ".tasks");
  }

  void attempt(std::size_t i, int threads) {
    const Task& t = g_.task(i);
    std::map<std::string, json> dep_out;
    DepStates dep_state;
    json dep_hashes = json::object();
    std::string blocker;
    bool degraded = false;  // a dependency failed or itself ran degraded
    {
      std::lock_guard lk(mu_);
      for (std::size_t d : g_.dep_indices(i)) {
        const TaskResult& r = results_[d];
        degraded = degraded || !succeeded(r.status) || r.outputs.value("degraded", false);
        dep_state[r.id] = {r.status, r.error};
        dep_out[r.id] = succeeded(r.status) ? r.outputs : json::object();
        dep_hashes[r.id] = succeeded(r.status) ? digests_[d] : to_string(r.status) + ": " + r.error;
        if (!succeeded(r.status) && blocker.empty()) blocker = r.id + " " + to_string(r.status);
      }
    }
    TaskResult res = results_[i];
    res.threads = threads;
    res.input_hash = fnv1a64_hex(
        canonical({{"kind", t.kind}, {"version", t.version}, {"inputs", t.inputs}, {"deps", dep_hashes}}));
    std::string digest;
    json files = json::object();
    const fs::path stamp_path = o_.out_dir / ".tasks" / stamp_name(t.id);
    std::optional<Held> claim;  // held until the stamp is written, below
    RunMode mode;
    if (o_.cancel && o_.cancel->load()) {
      res.status = TaskStatus::Cancelled;
      res.error = "not started: run interrupted";
    } else if (!blocker.empty() && !t.runs_after_failure) {
      res.status = TaskStatus::Skipped;
      res.error = "skipped because " + blocker;
    } else if (!o_.force && reuse(stamp_path, res, digest, files)) {
    } else {
      // Claimed while it runs: a process that finds it claimed waits, then reuses what the holder wrote.
      claim = wait_for_claim(t.id, stamp_path);
      if (!claim) {
        res.status = TaskStatus::Cancelled;
        res.error = "not started: run interrupted while another process held the task";
      } else if (!o_.force && claim->waited && reuse(stamp_path, res, digest, files)) {
      } else {
        mode.degraded = degraded && t.runs_after_failure;
        mode.beside = mode.degraded && intact_good(read_json(stamp_path), o_.out_dir);
        run(i, threads, res, dep_out, dep_state, digest, files, mode);
      }
    }
    if (res.status != TaskStatus::Reused)
      sink_.task_finished(t.id, res.status, res.seconds, res.error);
    else
      sink_.task_finished(t.id, res.status, 0.0, "");
    std::lock_guard lk(mu_);
    results_[i] = res;
    digests_[i] = digest;
    const json entry = result_json(res, digest, files);
    if (res.status == TaskStatus::Done && !mode.beside) write_text_atomic(stamp_path, entry.dump(1));
    manifest_tasks_[t.id] = entry;
    write_manifest_locked();
  }

  RunSummary finish(double seconds) {
    std::lock_guard lk(mu_);
    write_manifest_locked();
    return RunSummary{results_, seconds};
  }

 private:
  struct Held {
    detail::Claim claim;
    bool waited = false;
  };

  bool reuse(const fs::path& stamp_path, TaskResult& res, std::string& digest, json& files) const {
    const auto st = read_json(stamp_path);
    if (!st || !reusable(*st, res.input_hash, o_.out_dir)) return false;
    const std::string hash = res.input_hash;
    result_from_json(*st, res, digest, files);
    res.status = TaskStatus::Reused;
    res.input_hash = hash;
    return true;
  }

  // The claim on the task's stamp, waiting while another process holds it; nullopt if cancelled meanwhile.
  std::optional<Held> wait_for_claim(const std::string& id, const fs::path& stamp_path) {
    fs::path lock = stamp_path;
    lock.replace_extension(".lock");
    bool waited = false;
    for (;;) {
      auto c = detail::Claim::try_acquire(lock, placement(o_));
      if (c.state() == detail::Claim::State::Unsupported) {
        bool first = false;
        {
          std::lock_guard lk(mu_);
          first = !warned_unsupported_;
          warned_unsupported_ = true;
        }
        if (first)
          sink_.warning(id, c.error() +
                                ": tasks are not claimed, so two processes on this OUT could run "
                                "the same task at once");
        return Held{std::move(c), waited};
      }
      if (c.state() == detail::Claim::State::Held) return Held{std::move(c), waited};
      if (!waited)
        sink_.warning(id, "claimed by " + c.holder() + ": waiting for it to finish, then reusing its result");
      waited = true;
      if (o_.cancel && o_.cancel->load()) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::duration<double>(o_.claim_poll_s));
    }
  }

  void run(std::size_t i, int threads, TaskResult& res, const std::map<std::string, json>& dep_out,
           const DepStates& dep_state, std::string& digest, json& files, RunMode mode) {
    const Task& t = g_.task(i);
    sink_.task_started(t.id, t.kind);
    TaskCall call;
    call.id = t.id;
    call.input_hash = res.input_hash;
    call.threads = threads;
    for (const auto& [id, out] : dep_out) call.upstream[id] = out;
    for (const auto& [id, st] : dep_state) call.dep_states[id] = {to_string(st.first), st.second};
    std::optional<json> remote;
    try {
      // A degraded run stays here: only this process knows to write beside intact outputs.
      if (!mode.degraded) remote = ex_.run_elsewhere(g_, call);
    } catch (const std::exception& e) {
      remote = json{{"status", "failed"}, {"error", e.what()}, {"start", utc_now()}, {"end", utc_now()}};
    }
    if (!remote) {
      run_body(g_, i, o_, sink_, threads, dep_out, dep_state, res, digest, files, mode);
      return;
    }
    result_from_json(*remote, res, digest, files);
    if (res.status == TaskStatus::Reused) res.status = TaskStatus::Done;
    if (res.status != TaskStatus::Done) res.outputs = json::object();
  }

  void write_manifest_locked() {
    json m = {{"format", "slosh-manifest-1"},
              {"updated", utc_now()},
              {"meta", o_.meta},
              {"tasks", manifest_tasks_}};
    try {
      write_text_atomic(o_.out_dir / o_.manifest_name, m.dump(1));
    } catch (const std::exception& e) {
      // Once: a read-only OUT fails the same way after every task.
      if (!manifest_warned_)
        sink_.warning("manifest", std::string(e.what()) + " (the manifest is not updated)");
      manifest_warned_ = true;
    }
  }

  const TaskGraph& g_;
  Executor& ex_;
  const RunOptions& o_;
  NullSink null_;
  ProgressSink& sink_;
  std::mutex mu_;
  std::vector<TaskResult> results_;
  std::vector<std::string> digests_;
  json manifest_tasks_ = json::object();
  bool warned_unsupported_ = false;
  bool manifest_warned_ = false;
};

}  // namespace

RunSummary run_graph(const TaskGraph& graph, Executor& executor, const RunOptions& options) {
  graph.topological_order();  // validates deps and cycles before anything runs
  fs::create_directories(options.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  GraphRun run(graph, executor, options);
  executor.execute(graph, [&](std::size_t i, int threads) { run.attempt(i, threads); });
  return run.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

json run_call(const TaskGraph& graph, const TaskCall& call, const RunOptions& options) {
  const std::size_t i = graph.index(call.id);
  std::map<std::string, json> dep_out;
  DepStates dep_state;
  for (const std::string& d : graph.task(i).deps) {
    dep_out[d] = call.upstream.value(d, json::object());
    const json st = call.dep_states.value(d, json::array({"done", ""}));
    dep_state[d] = {parse_task_status(st.at(0).get<std::string>()), st.at(1).get<std::string>()};
  }
  NullSink none;
  ProgressSink& sink = options.progress ? *options.progress : none;
  TaskResult res;
  res.id = call.id;
  res.kind = graph.task(i).kind;
  res.input_hash = call.input_hash;
  std::string digest;
  json files = json::object();
  fs::create_directories(options.out_dir / ".tasks");
  run_body(graph, i, options, sink, call.threads, dep_out, dep_state, res, digest, files);
  const json entry = result_json(res, digest, files);
  // Stamped here too, so a finished task survives the loss of the process that asked for it.
  if (res.status == TaskStatus::Done)
    write_text_atomic(options.out_dir / ".tasks" / stamp_name(call.id), entry.dump(1));
  return entry;
}

json TaskCall::to_json() const {
  return {{"id", id},
          {"input_hash", input_hash},
          {"threads", threads},
          {"upstream", upstream},
          {"dep_states", dep_states}};
}

TaskCall TaskCall::from_json(const json& j) {
  TaskCall c;
  c.id = j.at("id").get<std::string>();
  c.input_hash = j.at("input_hash").get<std::string>();
  c.threads = j.value("threads", 1);
  c.upstream = j.value("upstream", json::object());
  c.dep_states = j.value("dep_states", json::object());
  return c;
}

// --------------------------------------------------------------------------------------- LocalExecutor

LocalExecutor::LocalExecutor(LocalExecutorOptions options) : options_(options) {
  if (options_.threads <= 0)
    options_.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (options_.heavy_slots <= 0) options_.heavy_slots = 1;
  if (options_.heavy_threads <= 0)
    options_.heavy_threads = std::max(1, options_.threads / options_.heavy_slots);
}

void LocalExecutor::execute(const TaskGraph& graph, const std::function<void(std::size_t, int)>& attempt) {
  namespace flow = tbb::flow;
  using msg = flow::continue_msg;
  const int nthreads = options_.threads;
  const int heavy_threads = options_.heavy_threads;
  // Light tasks run one thread each; a heavy task runs in its own arena of heavy_threads (the "remaining
  // cores"); at most heavy_slots heavy tasks at once, through a token buffer (no blocked workers).
  // One thread more than the arena's: a task that opens an arena of several threads (a heavy task, or a
  // light one that calls with_threads, as a whole-budget simulation of slosh verify does) gets them from the
  // workers outside the graph's arena. The thread that waits for the graph stays in the graph's arena, so
  // with exactly nthreads a nested arena entered on the only worker ran on that thread alone.
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(nthreads) + 1);
  tbb::task_arena arena(nthreads);
  arena.execute([&] {
    flow::graph g;
    flow::buffer_node<int> tokens(g);
    std::vector<std::unique_ptr<flow::continue_node<msg>>> entry(graph.size());  // fires when deps are done
    std::vector<flow::sender<msg>*> done(graph.size());                          // fires when task is done
    std::vector<std::unique_ptr<flow::buffer_node<msg>>> waits;
    std::vector<std::unique_ptr<flow::join_node<std::tuple<msg, int>, flow::reserving>>> joins;
    std::vector<std::unique_ptr<flow::function_node<std::tuple<msg, int>, msg>>> heavy_nodes;
    for (std::size_t i = 0; i < graph.size(); ++i) {
      if (!graph.task(i).heavy) {
        entry[i] = std::make_unique<flow::continue_node<msg>>(g, [&, i](const msg&) {
          tbb::task_arena one(1);
          one.execute([&] { attempt(i, 1); });
          return msg{};
        });
        done[i] = entry[i].get();
        continue;
      }
      entry[i] = std::make_unique<flow::continue_node<msg>>(g, [](const msg&) { return msg{}; });
      waits.push_back(std::make_unique<flow::buffer_node<msg>>(g));
      joins.push_back(std::make_unique<flow::join_node<std::tuple<msg, int>, flow::reserving>>(g));
      heavy_nodes.push_back(std::make_unique<flow::function_node<std::tuple<msg, int>, msg>>(
          g, flow::unlimited, [&, i](const std::tuple<msg, int>& in) {
            tbb::task_arena mine(heavy_threads);
            mine.execute([&] { attempt(i, heavy_threads); });
            tokens.try_put(std::get<1>(in));
            return msg{};
          }));
      flow::make_edge(*entry[i], *waits.back());
      flow::make_edge(*waits.back(), flow::input_port<0>(*joins.back()));
      flow::make_edge(tokens, flow::input_port<1>(*joins.back()));
      flow::make_edge(*joins.back(), *heavy_nodes.back());
      done[i] = heavy_nodes.back().get();
    }
    for (std::size_t i = 0; i < graph.size(); ++i)
      for (std::size_t d : graph.dep_indices(i)) flow::make_edge(*done[d], *entry[i]);
    for (int k = 0; k < options_.heavy_slots; ++k) tokens.try_put(k);
    for (std::size_t i = 0; i < graph.size(); ++i)
      if (graph.dep_indices(i).empty()) entry[i]->try_put(msg{});
    g.wait_for_all();
  });
}

}  // namespace slosh::pipeline
