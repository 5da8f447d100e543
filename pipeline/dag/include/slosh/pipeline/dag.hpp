#pragma once
// A generic, stage-agnostic task runner: tasks with dependencies, content-hashed inputs, a manifest, reuse
// of finished work, failure isolation, cancellation, and an Executor that decides where tasks run.
// `slosh study` and `slosh verify` both build a TaskGraph and hand it to run_graph().
//
// Usage:
//   slosh::pipeline::TaskGraph g;
//   g.add({.id = "a", .kind = "demo", .inputs = {{"x", 1}},
//          .run = [](slosh::pipeline::Context& c) {
//            c.write_text("a.txt", "hello\n");              // atomic, under c.out_dir()
//            return nlohmann::json{{"files", {"a.txt"}}, {"value", 42}};
//          }});
//   g.add({.id = "b", .kind = "demo", .deps = {"a"},
//          .run = [](slosh::pipeline::Context& c) { return nlohmann::json{{"twice", 2 *
//          c.upstream("a")["value"].get<int>()}}; }});
//   slosh::pipeline::LocalExecutor ex({.threads = 2});
//   slosh::pipeline::RunOptions opt;  opt.out_dir = "out";
//   auto summary = slosh::pipeline::run_graph(g, ex, opt);   // summary.ok() false if any task failed
//
// Semantics.
// - A task's identity for reuse is its input hash: FNV-1a 64 of the canonical JSON (sorted keys, no
//   whitespace) of {kind, version, inputs, and for each dependency its id and output digest}. The output
//   digest is the hash of the dependency's outputs JSON plus the size and content hash of each file it lists.
//   So a change anywhere upstream reruns exactly the tasks downstream of it.
// - Outputs are JSON returned by run(). The runner interprets one key only: "files", a list of paths relative
//   to out_dir; all must exist for the task to be reused. Everything else is passed to dependants verbatim
//   (ctx.upstream(id)) and stored in the manifest, so a reused task gives its dependants the same outputs.
// - Reuse: when a task finishes, a stamp OUT/.tasks/<id>.json (input hash, status, outputs) is written
//   atomically. A task whose stamp has the same input hash, status "done", and whose files all exist, is
//   not run again (status "reused"); the stamp is read when the task's turn comes, so work finished by
//   another process (a job-array element, an MPI rank) on the same OUT is reused too. RunOptions::force
//   reruns everything.
// - Failure: run() throwing marks the task "failed" with the exception's message; its dependants become
//   "skipped" (error names the failed dependency) unless they set `runs_after_failure` (tables, reports),
//   in which case they run and see the failure through ctx.dep_status()/ctx.dep_error(). Independent tasks
//   go on. Failed and skipped tasks are retried on the next run.
// - Degraded runs: a task with `runs_after_failure` whose dependency failed, or produced degraded outputs
//   itself, runs degraded; its outputs get "degraded": true. If its last stamp holds good (not degraded)
//   outputs whose files are intact, it writes beside them instead (ctx.path() maps a.md to a.partial.md,
//   the outputs' "files" name the partial files, "beside": true) and no stamp is written: a failing run
//   never overwrites the last good tables and report.
// - Cancellation: RunOptions::cancel (e.g. set by a SIGINT handler) stops new tasks from starting
//   ("cancelled"); running tasks should poll ctx.cancelled() (the SPH stage passes it to the solver, which
//   writes a checkpoint). A task that returns after cancellation has been requested is recorded normally; a
//   task that throws CancelledError is recorded "cancelled" and is rerun next time (resuming from whatever
//   it saved, e.g. a checkpoint: ctx.input_hash() lets it check that a checkpoint belongs to these inputs).
// - Manifest: OUT/<manifest_name> (JSON) holds every task with kind, input hash, status, start and end
//   (UTC ISO 8601), seconds, error, outputs, threads, ran_on (host, pid; rank or shard), plus
//   RunOptions::meta (versions, study). It is
//   rewritten atomically after every task finishes, so a kill -9 loses only the tasks in flight.
//
// - Claims: before a task runs, its stamp is claimed with an exclusive lock on OUT/.tasks/<id>.lock (an
//   open-file-description fcntl lock, released by the kernel when its holder dies, kill -9 included; NFS
//   v4 honours it across machines). A process that finds the claim held waits for it, then reuses the
//   stamp the holder wrote (or runs the task itself if the holder failed or died). So two processes on the
//   same OUT (job-array shards started twice, an MPI run beside a local one) never run one task at once.
//
// Executors and other machines. An Executor only decides *where and when* each task's attempt runs,
// respecting dependencies; hashing, reuse, claims, manifest and failure propagation live in run_graph() and
// are shared by every executor. LocalExecutor uses a oneTBB flow graph (one continue_node per task; heavy
// tasks pass through a token buffer so at most `heavy_slots` run at once, each with `heavy_threads` threads
// in its own task_arena). An executor that runs a task's body in another process overrides run_elsewhere():
// run_graph() hands it a TaskCall (the task id, its input hash and its dependencies' outputs), the other
// process, which built the same graph, runs run_call() on the shared OUT and returns the task's entry,
// which run_graph() records as if the task had run here (with the host, pid and rank it ran on).
//   - MPI (mpi.hpp, `mpirun -n N slosh study`): every rank builds the same graph from the same study file;
//     rank 0 runs run_graph() with an MpiExecutor that runs light tasks itself and sends each heavy task's
//     call to an idle rank; the others run mpi_worker().
//   - Job arrays (`slosh study --shard K/N`): element K runs the K-th of N cost-balanced shares of the heavy
//     tasks (balance_shares()) into the shared OUT; a final ordinary run reuses every finished task through
//     its stamp. No stage code changes in either case.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slosh::pipeline {

using json = nlohmann::json;

/// Thrown by a task that stopped because cancellation was requested (it is rerun next time).
class CancelledError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class TaskStatus { Pending, Running, Done, Reused, Failed, Skipped, Cancelled };
/// "pending", "running", "done", "reused", "failed", "skipped", "cancelled".
std::string to_string(TaskStatus s);
TaskStatus parse_task_status(const std::string& s);
/// done or reused.
inline bool succeeded(TaskStatus s) { return s == TaskStatus::Done || s == TaskStatus::Reused; }

/// Receives progress of running tasks (the terminal printer, a test recorder, nothing).
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual void task_started(const std::string& /*id*/, const std::string& /*kind*/) {}
  /// The task was handed to another process ({"rank", "host", "pid", "threads"}; MpiExecutor).
  virtual void task_placed(const std::string& /*id*/, const json& /*where*/) {}
  /// `done` of `total` in `unit` (e.g. simulated seconds); called as often as the task likes.
  virtual void task_progress(const std::string& /*id*/, double /*done*/, double /*total*/,
                             const std::string& /*unit*/) {}
  virtual void task_finished(const std::string& /*id*/, TaskStatus /*status*/, double /*seconds*/,
                             const std::string& /*error*/) {}
  /// A loud warning (printed even in quiet mode, to stderr).
  virtual void warning(const std::string& /*id*/, const std::string& /*message*/) {}
};

class TaskGraph;
struct RunOptions;

/// A task's run as handed to another process that built the same graph: what its Context needs.
struct TaskCall {
  std::string id, input_hash;
  int threads = 1;
  json upstream = json::object();    ///< dependency id -> its outputs (empty if it did not succeed)
  json dep_states = json::object();  ///< dependency id -> [status, error]
  json to_json() const;
  static TaskCall from_json(const json& j);
};

/// What a running task sees: its folder, its dependencies' outputs, its thread budget, cancellation.
class Context {
 public:
  Context(const TaskGraph& graph, std::size_t index, const RunOptions& options, ProgressSink& sink,
          std::string input_hash, int threads, const std::map<std::string, json>* dep_outputs,
          const std::map<std::string, std::pair<TaskStatus, std::string>>* dep_states, bool beside = false);

  const std::string& id() const;
  /// The task's own `inputs` (as hashed).
  const json& inputs() const;
  const std::filesystem::path& out_dir() const;
  /// The task's input hash (16 hex digits).
  const std::string& input_hash() const { return hash_; }
  /// Threads this task may use (pass to slosh::with_threads).
  int threads() const { return threads_; }
  bool cancelled() const;
  std::atomic<bool>* cancel_flag() const;
  /// RunOptions::force: the task is rerun on request, so it must not resume saved work (a checkpoint).
  bool force() const;
  /// Outputs of dependency `dep_id` (empty object if it failed or was skipped).
  const json& upstream(const std::string& dep_id) const;
  TaskStatus dep_status(const std::string& dep_id) const;
  std::string dep_error(const std::string& dep_id) const;
  void progress(double done, double total, const std::string& unit = "s") const;
  void warn(const std::string& message) const;
  /// out_dir()/rel, with parent folders created; out_dir()/partial_name(rel) when the task writes beside
  /// its last good outputs (see "Degraded runs" above).
  std::filesystem::path path(const std::string& rel) const;
  /// Writes out_dir()/rel atomically.
  void write_text(const std::string& rel, const std::string& text) const;

 private:
  const TaskGraph& graph_;
  std::size_t index_;
  const RunOptions& options_;
  ProgressSink& sink_;
  std::string hash_;
  int threads_;
  const std::map<std::string, json>* dep_outputs_;
  const std::map<std::string, std::pair<TaskStatus, std::string>>* dep_states_;
  bool beside_ = false;
};

/// "tables/table1.md" -> "tables/table1.partial.md": where a degraded run writes beside a good file.
std::string partial_name(const std::string& rel);

struct Task {
  std::string id{};                 ///< unique, file-name safe ("sph/box-67-kobe")
  std::string kind{};               ///< stage name ("sph", "table1", ...)
  std::vector<std::string> deps{};  ///< ids of tasks that must finish first
  json inputs = json::object();     ///< everything the result depends on besides upstream outputs
  std::string version = "1";        ///< bump when the stage's code changes its results
  bool heavy = false;               ///< a long multi-threaded task (SPH run): limited slots, many threads
  bool runs_after_failure = false;  ///< run even if a dependency failed (tables, plots, report)
  std::function<json(Context&)> run{};
};

class TaskGraph {
 public:
  /// Adds a task; throws std::invalid_argument on a duplicate id.
  std::size_t add(Task task);
  /// Checks that deps exist and there is no cycle; returns a topological order.
  std::vector<std::size_t> topological_order() const;
  std::size_t size() const { return tasks_.size(); }
  const Task& task(std::size_t i) const { return tasks_.at(i); }
  const Task& task(const std::string& id) const;
  std::size_t index(const std::string& id) const;
  bool contains(const std::string& id) const { return by_id_.count(id) != 0; }
  /// Indices of the dependencies of task i.
  const std::vector<std::size_t>& dep_indices(std::size_t i) const;
  /// The subgraph of tasks whose id matches `pattern` (glob: * and ?) plus everything they depend on.
  TaskGraph select(const std::string& pattern) const;
  /// The subgraph of the tasks `ids` (each must exist) plus everything they depend on.
  TaskGraph select_ids(const std::vector<std::string>& ids) const;
  /// FNV-1a of every task's id, kind, version, flags, deps and inputs: equal graphs built by other
  /// processes (MPI ranks) have equal fingerprints.
  std::string fingerprint() const;

 private:
  std::vector<Task> tasks_;
  std::map<std::string, std::size_t> by_id_;
  mutable std::vector<std::vector<std::size_t>> dep_index_;
};

/// Places task attempts; see the header comment for executors on other machines.
class Executor {
 public:
  virtual ~Executor() = default;
  /// Calls attempt(i) exactly once for every task i, each only after attempt() returned for all its
  /// dependencies; attempts of independent tasks may run concurrently. `threads` is the budget to give
  /// the task (attempt passes it to the Context).
  virtual void execute(const TaskGraph& graph,
                       const std::function<void(std::size_t i, int threads)>& attempt) = 0;
  /// Called by run_graph() inside attempt() for a task that must run (not reused, claimed): the entry
  /// (run_call()'s result) of running it in another process, or nullopt to run it in this one.
  virtual std::optional<json> run_elsewhere(const TaskGraph& /*graph*/, const TaskCall& /*call*/) {
    return std::nullopt;
  }
};

struct LocalExecutorOptions {
  int threads = 0;        ///< total worker threads (0 = all cores)
  int heavy_slots = 1;    ///< heavy tasks running at once
  int heavy_threads = 0;  ///< threads per heavy task (0 = threads / heavy_slots)
};

/// Runs tasks on this machine through a oneTBB flow graph.
class LocalExecutor final : public Executor {
 public:
  explicit LocalExecutor(LocalExecutorOptions options = {});
  void execute(const TaskGraph& graph, const std::function<void(std::size_t, int)>& attempt) override;
  const LocalExecutorOptions& options() const { return options_; }

 private:
  LocalExecutorOptions options_;
};

struct RunOptions {
  std::filesystem::path out_dir = "out";
  std::string manifest_name = "manifest.json";
  bool force = false;                   ///< rerun everything
  std::atomic<bool>* cancel = nullptr;  ///< set to stop (SIGINT); tasks may pass it on (the solver)
  ProgressSink* progress = nullptr;     ///< null: silent
  json meta = json::object();           ///< stored in the manifest ("versions", "study", ...)
  json ran_on = json::object();         ///< added to each task run here (e.g. {"rank": 0}, {"shard": "1/4"})
  double claim_poll_s = 1.0;            ///< how often a task claimed by another process is checked
};

struct TaskResult {
  std::string id, kind, input_hash;
  TaskStatus status = TaskStatus::Pending;
  std::string error;
  json outputs = json::object();
  std::string start, end;  ///< UTC ISO 8601 (empty if not run)
  double seconds = 0.0;
  int threads = 0;
  json ran_on = json::object();  ///< where it ran: {"host", "pid"} plus RunOptions::ran_on ("rank", "shard")
};

struct RunSummary {
  std::vector<TaskResult> tasks;  ///< in graph order
  double seconds = 0.0;
  std::size_t count(TaskStatus s) const;
  bool ok() const;  ///< nothing failed, skipped or cancelled
  const TaskResult& at(const std::string& id) const;
};

/// Runs the graph: hashes, reuses, executes, writes the manifest. Never throws for a task's failure.
RunSummary run_graph(const TaskGraph& graph, Executor& executor, const RunOptions& options);

/// Runs the body of call.id here, on call.threads threads, in options.out_dir (the other side of
/// Executor::run_elsewhere): returns the task's manifest entry (status done, failed or cancelled, outputs,
/// files, times, ran_on) and writes its stamp when done. Never throws for the task's failure.
json run_call(const TaskGraph& graph, const TaskCall& call, const RunOptions& options);

/// Estimated work of each heavy task (task id -> cost in any one unit, e.g. particle-steps).
using WorkEstimate = std::map<std::string, double>;
/// Splits `work` into n shares of near-equal total cost, deterministically: longest first, each to the
/// share with the least cost so far (LPT; Graham 1969: at most 4/3 of the best makespan); ties by id and by
/// share index. Each share lists its ids longest first.
std::vector<std::vector<std::string>> balance_shares(const WorkEstimate& work, int n);

/// FNV-1a 64-bit hash of bytes, as 16 lower-case hex digits (stable across machines and runs).
std::string fnv1a64_hex(const std::string& bytes);
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t seed = 0xcbf29ce484222325ULL);
/// fnv1a64_hex of a file's bytes, read in blocks (outputs and binaries of any size); nullopt when it is not a
/// regular file, cannot be opened or fails part way.
std::optional<std::string> file_fnv1a64_hex(const std::filesystem::path& path);
/// Canonical JSON text (object keys sorted, no whitespace, shortest round-trip numbers).
std::string canonical(const json& j);
/// Current UTC time as ISO 8601 ("2026-12-13T01:50:00Z").
std::string utc_now();

}  // namespace slosh::pipeline
