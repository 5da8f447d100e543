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

std::string file_digest(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a64(buf.data(), static_cast<std::size_t>(in.gcount()), h);
  }
  return fmt::format("{:016x}", h);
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
    files[f.get<std::string>()] = {{"size", fs::file_size(p, ec)}, {"fnv1a64", file_digest(p)}};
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
          {"outputs", r.outputs},
          {"output_digest", digest},
          {"files", files}};
}

class GraphRun {
 public:
  GraphRun(const TaskGraph& g, const RunOptions& o)
      : g_(g), o_(o), sink_(o.progress ? *o.progress : null_), results_(g.size()), digests_(g.size()) {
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
    std::map<std::string, std::pair<TaskStatus, std::string>> dep_state;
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
    bool beside = false;
    if (o_.cancel && o_.cancel->load()) {
      res.status = TaskStatus::Cancelled;
      res.error = "not started: run interrupted";
    } else if (!blocker.empty() && !t.runs_after_failure) {
      res.status = TaskStatus::Skipped;
      res.error = "skipped because " + blocker;
    } else if (auto st = read_json(stamp_path);
               !o_.force && st && reusable(*st, res.input_hash, o_.out_dir)) {
      res.status = TaskStatus::Reused;
      res.outputs = st->value("outputs", json::object());
      res.start = st->value("start", "");
      res.end = st->value("end", "");
      res.seconds = st->value("seconds", 0.0);
      digest = st->value("output_digest", "");
      files = st->value("files", json::object());
    } else {
      degraded = degraded && t.runs_after_failure;
      beside = degraded && intact_good(read_json(stamp_path), o_.out_dir);
      execute(t, i, threads, res, dep_out, dep_state, digest, files, degraded, beside);
    }
    if (res.status != TaskStatus::Reused)
      sink_.task_finished(t.id, res.status, res.seconds, res.error);
    else
      sink_.task_finished(t.id, res.status, 0.0, "");
    std::lock_guard lk(mu_);
    results_[i] = res;
    digests_[i] = digest;
    const json entry = result_json(res, digest, files);
    if (res.status == TaskStatus::Done && !beside) write_text_atomic(stamp_path, entry.dump(1));
    manifest_tasks_[t.id] = entry;
    write_manifest_locked();
  }

  RunSummary finish(double seconds) {
    std::lock_guard lk(mu_);
    write_manifest_locked();
    return RunSummary{results_, seconds};
  }

 private:
  void execute(const Task& t, std::size_t i, int threads, TaskResult& res,
               const std::map<std::string, json>& dep_out,
               const std::map<std::string, std::pair<TaskStatus, std::string>>& dep_state,
               std::string& digest, json& files, bool degraded, bool beside) {
    sink_.task_started(t.id, t.kind);
    res.start = utc_now();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      Context ctx(g_, i, o_, sink_, res.input_hash, threads, &dep_out, &dep_state, beside);
      res.outputs = t.run(ctx);
      if (!res.outputs.is_object()) res.outputs = json{{"value", res.outputs}};
      if (degraded) res.outputs["degraded"] = true;
      if (beside) {
        res.outputs["beside"] = true;
        if (res.outputs.contains("files"))
          for (auto& f : res.outputs["files"]) f = partial_name(f.get<std::string>());
      }
      std::string missing;
      files = describe_files(o_.out_dir, res.outputs, missing);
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
  const RunOptions& o_;
  NullSink null_;
  ProgressSink& sink_;
  std::mutex mu_;
  std::vector<TaskResult> results_;
  std::vector<std::string> digests_;
  json manifest_tasks_ = json::object();
  bool manifest_warned_ = false;
};

}  // namespace

RunSummary run_graph(const TaskGraph& graph, Executor& executor, const RunOptions& options) {
  graph.topological_order();  // validates deps and cycles before anything runs
  fs::create_directories(options.out_dir);
  const auto t0 = std::chrono::steady_clock::now();
  GraphRun run(graph, options);
  executor.execute(graph, [&](std::size_t i, int threads) { run.attempt(i, threads); });
  return run.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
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
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(nthreads));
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
