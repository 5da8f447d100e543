// The task runner: graph checks, hashing, reuse through stamps, failure propagation, the manifest.
#include "slosh/pipeline/dag.hpp"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/analysis.hpp"

namespace slosh::pipeline {
namespace fs = std::filesystem;

std::string to_string(TaskStatus s) {
  switch (s) {
    case TaskStatus::Pending:
      return "pending";
    case TaskStatus::Running:
      return "running";
    case TaskStatus::Done:
      return "done";
    case TaskStatus::Reused:
      return "reused";
    case TaskStatus::Failed:
      return "failed";
    case TaskStatus::Skipped:
      return "skipped";
    case TaskStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

TaskStatus parse_task_status(const std::string& s) {
  for (auto st : {TaskStatus::Pending, TaskStatus::Running, TaskStatus::Done, TaskStatus::Reused,
                  TaskStatus::Failed, TaskStatus::Skipped, TaskStatus::Cancelled})
    if (to_string(st) == s) return st;
  throw InputError(fmt::format("unknown task status '{}'", s));
}

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t seed) {
  // FNV-1a, 64-bit (Fowler, Noll, Vo): offset basis 0xcbf29ce484222325, prime 0x100000001b3.
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = seed;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string fnv1a64_hex(const std::string& bytes) {
  return fmt::format("{:016x}", fnv1a64(bytes.data(), bytes.size()));
}

std::optional<std::string> file_fnv1a64_hex(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;  // a folder opens, and reads as empty
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint64_t h = fnv1a64(nullptr, 0);
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a64(buf.data(), static_cast<std::size_t>(in.gcount()), h);
  }
  if (in.bad()) return std::nullopt;  // a read error part way: the hash of a prefix is no file's hash
  return fmt::format("{:016x}", h);
}

// nlohmann::json objects are std::map-backed: dump() already sorts keys and prints numbers round-trip.
std::string canonical(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// ---------------------------------------------------------------------------------------------- graph

std::size_t TaskGraph::add(Task task) {
  if (task.id.empty()) throw std::invalid_argument("task with an empty id");
  if (by_id_.count(task.id)) throw std::invalid_argument("duplicate task id '" + task.id + "'");
  if (!task.run) throw std::invalid_argument("task '" + task.id + "' has no run function");
  by_id_[task.id] = tasks_.size();
  tasks_.push_back(std::move(task));
  dep_index_.clear();
  return tasks_.size() - 1;
}

const Task& TaskGraph::task(const std::string& id) const { return tasks_.at(index(id)); }

std::size_t TaskGraph::index(const std::string& id) const {
  auto it = by_id_.find(id);
  if (it == by_id_.end()) throw std::invalid_argument("no task '" + id + "'");
  return it->second;
}

const std::vector<std::size_t>& TaskGraph::dep_indices(std::size_t i) const {
  if (dep_index_.size() != tasks_.size()) {
    std::vector<std::vector<std::size_t>> d(tasks_.size());
    for (std::size_t k = 0; k < tasks_.size(); ++k)
      for (const auto& dep : tasks_[k].deps) {
        auto it = by_id_.find(dep);
        if (it == by_id_.end())
          throw std::invalid_argument("task '" + tasks_[k].id + "' depends on unknown task '" + dep + "'");
        d[k].push_back(it->second);
      }
    dep_index_ = std::move(d);
  }
  return dep_index_.at(i);
}

std::vector<std::size_t> TaskGraph::topological_order() const {
  // Kahn's algorithm, ties broken by insertion order (deterministic).
  const std::size_t n = tasks_.size();
  std::vector<std::size_t> indeg(n, 0);
  std::vector<std::vector<std::size_t>> users(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d : dep_indices(i)) {
      ++indeg[i];
      users[d].push_back(i);
    }
  std::set<std::size_t> ready;
  for (std::size_t i = 0; i < n; ++i)
    if (indeg[i] == 0) ready.insert(i);
  std::vector<std::size_t> order;
  while (!ready.empty()) {
    const std::size_t i = *ready.begin();
    ready.erase(ready.begin());
    order.push_back(i);
    for (std::size_t u : users[i])
      if (--indeg[u] == 0) ready.insert(u);
  }
  if (order.size() != n) {
    for (std::size_t i = 0; i < n; ++i)
      if (indeg[i] != 0) throw std::invalid_argument("dependency cycle through task '" + tasks_[i].id + "'");
  }
  return order;
}

TaskGraph TaskGraph::select(const std::string& pattern) const {
  std::vector<std::string> ids;
  for (const auto& t : tasks_)
    if (analysis::id_matches(pattern, t.id)) ids.push_back(t.id);
  return select_ids(ids);
}

TaskGraph TaskGraph::select_ids(const std::vector<std::string>& ids) const {
  std::vector<bool> keep(tasks_.size(), false);
  std::vector<std::size_t> stack;
  for (const auto& id : ids) stack.push_back(index(id));
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    if (keep[i]) continue;
    keep[i] = true;
    for (std::size_t d : dep_indices(i)) stack.push_back(d);
  }
  TaskGraph g;
  for (std::size_t i = 0; i < tasks_.size(); ++i)
    if (keep[i]) g.add(tasks_[i]);
  return g;
}

std::string TaskGraph::fingerprint() const {
  json all = json::array();
  for (const auto& t : tasks_)
    all.push_back({t.id, t.kind, t.version, t.heavy, t.runs_after_failure, t.deps, t.inputs});
  return fnv1a64_hex(canonical(all));
}

std::vector<std::vector<std::string>> balance_shares(const WorkEstimate& work, int n) {
  if (n < 1) throw std::invalid_argument("balance_shares: need at least one share");
  std::vector<std::pair<std::string, double>> items(work.begin(), work.end());  // sorted by id
  std::stable_sort(items.begin(), items.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::vector<std::string>> shares(static_cast<std::size_t>(n));
  std::vector<double> load(static_cast<std::size_t>(n), 0.0);
  for (const auto& [id, cost] : items) {
    const auto k = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    shares[k].push_back(id);
    load[k] += cost;
  }
  return shares;
}

// -------------------------------------------------------------------------------------------- context

Context::Context(const TaskGraph& graph, std::size_t index, const RunOptions& options, ProgressSink& sink,
                 std::string input_hash, int threads, const std::map<std::string, json>* dep_outputs,
                 const std::map<std::string, std::pair<TaskStatus, std::string>>* dep_states, bool beside)
    : graph_(graph),
      index_(index),
      options_(options),
      sink_(sink),
      hash_(std::move(input_hash)),
      threads_(threads),
      dep_outputs_(dep_outputs),
      dep_states_(dep_states),
      beside_(beside) {}

const std::string& Context::id() const { return graph_.task(index_).id; }
const json& Context::inputs() const { return graph_.task(index_).inputs; }
const fs::path& Context::out_dir() const { return options_.out_dir; }
bool Context::cancelled() const { return options_.cancel && options_.cancel->load(); }
std::atomic<bool>* Context::cancel_flag() const { return options_.cancel; }
bool Context::force() const { return options_.force; }

const json& Context::upstream(const std::string& dep_id) const {
  auto it = dep_outputs_->find(dep_id);
  if (it == dep_outputs_->end())
    throw std::invalid_argument("task '" + id() + "' asked for outputs of '" + dep_id +
                                "', not a dependency");
  return it->second;
}

TaskStatus Context::dep_status(const std::string& dep_id) const {
  auto it = dep_states_->find(dep_id);
  if (it == dep_states_->end())
    throw std::invalid_argument("'" + dep_id + "' is not a dependency of " + id());
  return it->second.first;
}

std::string Context::dep_error(const std::string& dep_id) const {
  auto it = dep_states_->find(dep_id);
  return it == dep_states_->end() ? std::string() : it->second.second;
}

void Context::progress(double done, double total, const std::string& unit) const {
  sink_.task_progress(id(), done, total, unit);
}
void Context::warn(const std::string& message) const { sink_.warning(id(), message); }

std::string partial_name(const std::string& rel) {
  const fs::path p(rel);
  return (p.parent_path() / (p.stem().string() + ".partial" + p.extension().string())).string();
}

fs::path Context::path(const std::string& rel) const {
  fs::path p = options_.out_dir / (beside_ ? partial_name(rel) : rel);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  return p;
}

void Context::write_text(const std::string& rel, const std::string& text) const {
  write_text_atomic(path(rel), text);
}

// -------------------------------------------------------------------------------------------- summary

std::size_t RunSummary::count(TaskStatus s) const {
  return static_cast<std::size_t>(
      std::count_if(tasks.begin(), tasks.end(), [&](const TaskResult& r) { return r.status == s; }));
}
bool RunSummary::ok() const {
  return count(TaskStatus::Failed) == 0 && count(TaskStatus::Skipped) == 0 &&
         count(TaskStatus::Cancelled) == 0 && count(TaskStatus::Pending) == 0;
}
const TaskResult& RunSummary::at(const std::string& id) const {
  for (const auto& t : tasks)
    if (t.id == id) return t;
  throw std::invalid_argument("no task result '" + id + "'");
}

}  // namespace slosh::pipeline
