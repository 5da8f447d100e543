// Rank 0's MpiExecutor (mpi.hpp): a dependency scheduler whose light tasks run on rank 0's threads and
// whose heavy tasks wait in run_elsewhere() while the main thread (the only one that calls MPI) hands
// their calls to idle ranks, relays progress and watches the ranks' heartbeats.
#include <signal.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <deque>
#include <future>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "claim.hpp"
#include "mpi_wire.hpp"
#include "scheduler.hpp"
#include "slosh/common/error.hpp"
#include "slosh/pipeline/mpi.hpp"

namespace slosh::pipeline {
namespace wire = detail::wire;

namespace {

class NullSink final : public ProgressSink {};

struct Worker {
  RankInfo info;
  bool alive = true;
  std::string task;  ///< running task id ("" = idle)
  wire::Clock::time_point heard;
};

/// A heavy task's call waiting for (or running on) a rank.
struct Pending {
  TaskCall call;
  double cost = 0;
  std::promise<std::optional<json>> result;
};

json failed_entry(const std::string& error) {
  return {{"status", "failed"}, {"error", error}, {"start", utc_now()}, {"end", utc_now()}};
}

constexpr const char* kNoRankLeft =
    "not started: every worker rank was lost (rank 0 runs light tasks only); rerun to finish it";

std::string where(const RankInfo& r) { return fmt::format("rank {} @ {}", r.rank, r.host); }

}  // namespace

struct MpiExecutor::State {
  MpiSession& session;
  MpiOptions o;
  NullSink none;
  ProgressSink& sink;
  wire::Outbox out;
  std::vector<Worker> workers;  // ranks 1 .. size-1
  std::mutex mu;
  std::deque<std::shared_ptr<Pending>> queue;  // longest first
  std::map<std::string, std::shared_ptr<Pending>> running;
  bool cancel_sent = false;
  std::string self_host;

  State(MpiSession& s, MpiOptions opt)
      : session(s), o(std::move(opt)), sink(o.progress ? *o.progress : none), self_host(s.host()) {}

  bool any_alive() const {
    return std::any_of(workers.begin(), workers.end(), [](const Worker& w) { return w.alive; });
  }
  void handle(const wire::Message& m);
  void assign();
  void watch(wire::Clock::time_point now);
  void lose(Worker& w, const std::string& why);
  void on_cancel();
  void dispatch_until(const std::function<bool()>& finished);
};

void MpiExecutor::State::handle(const wire::Message& m) {
  if (m.source < 1 || m.source > static_cast<int>(workers.size())) return;
  Worker& w = workers[static_cast<std::size_t>(m.source - 1)];
  if (!w.alive) return;
  w.heard = wire::Clock::now();
  const json& b = m.body;
  if (m.tag == wire::kBeat && b.contains("id") && b.value("id", "") == w.task) {
    sink.task_progress(w.task, b.value("done", 0.0), b.value("total", 0.0), b.value("unit", "s"));
  } else if (m.tag == wire::kWarn) {
    sink.warning(b.value("id", w.task), where(w.info) + ": " + b.value("message", ""));
  } else if (m.tag == wire::kDone) {
    std::lock_guard lk(mu);
    if (auto it = running.find(w.task); it != running.end()) {
      it->second->result.set_value(b);
      running.erase(it);
    }
    w.task.clear();
  }
}

void MpiExecutor::State::assign() {
  std::lock_guard lk(mu);
  for (auto& w : workers) {
    if (queue.empty()) return;
    if (!w.alive || !w.task.empty()) continue;
    auto p = queue.front();
    queue.pop_front();
    p->call.threads = w.info.threads;
    out.send(w.info.rank, wire::kCall, p->call.to_json());
    w.task = p->call.id;
    w.heard = wire::Clock::now();
    running[p->call.id] = p;
    sink.task_placed(
        p->call.id,
        {{"rank", w.info.rank}, {"host", w.info.host}, {"pid", w.info.pid}, {"threads", w.info.threads}});
  }
}

void MpiExecutor::State::lose(Worker& w, const std::string& why) {
  session.lost_a_rank();
  sink.warning(w.task.empty() ? "mpi" : w.task,
               where(w.info) + fmt::format(" (pid {}) lost: {}", w.info.pid, why));
  std::lock_guard lk(mu);
  w.alive = false;  // read by run_elsewhere() under mu
  if (auto it = running.find(w.task); it != running.end()) {
    json e = failed_entry(
        fmt::format("{} (pid {}) was lost while running it ({}); rerun to resume it from its checkpoint",
                    where(w.info), w.info.pid, why));
    e["ran_on"] = {{"rank", w.info.rank}, {"host", w.info.host}, {"pid", w.info.pid}};
    e["threads"] = w.info.threads;
    it->second->result.set_value(e);
    running.erase(it);
  }
  w.task.clear();
  if (any_alive()) return;
  for (auto& p : queue) p->result.set_value(failed_entry(kNoRankLeft));
  queue.clear();
}

void MpiExecutor::State::watch(wire::Clock::time_point now) {
  for (auto& w : workers) {
    if (!w.alive) continue;
    // A rank on this host whose process is gone is lost at once; others after rank_timeout_s of silence.
    if (w.info.host == self_host && ::kill(static_cast<pid_t>(w.info.pid), 0) != 0 && errno == ESRCH)
      lose(w, "its process ended");
    else if (std::chrono::duration<double>(now - w.heard).count() > o.rank_timeout_s)
      lose(w, fmt::format("silent for {:.0f} s", o.rank_timeout_s));
  }
}

void MpiExecutor::State::on_cancel() {
  if (cancel_sent || !o.cancel || !o.cancel->load()) return;
  cancel_sent = true;
  for (auto& w : workers)
    if (w.alive && !w.task.empty()) out.send(w.info.rank, wire::kCancel, json::object());
  std::lock_guard lk(mu);
  for (auto& p : queue)
    p->result.set_value(json{{"status", "cancelled"}, {"error", "not started: run interrupted"}});
  queue.clear();
}

void MpiExecutor::State::dispatch_until(const std::function<bool()>& finished) {
  auto beat = wire::Clock::now();
  while (!finished()) {
    bool got = false;
    while (auto m = wire::poll(o.rank_timeout_s)) {
      got = true;
      handle(*m);
    }
    on_cancel();
    assign();
    const auto now = wire::Clock::now();
    if (std::chrono::duration<double>(now - beat).count() >= o.beat_s) {
      for (const auto& w : workers)
        if (w.alive) out.send(w.info.rank, wire::kBeat, json::object());
      beat = now;
    }
    watch(now);
    out.progress();
    if (!got) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

MpiExecutor::MpiExecutor(MpiSession& session, MpiOptions options)
    : st_(std::make_unique<State>(session, std::move(options))) {}

MpiExecutor::~MpiExecutor() = default;

std::vector<RankInfo> MpiExecutor::handshake(const TaskGraph& graph) {
  auto& s = *st_;
  const std::string mine = graph.fingerprint();
  s.workers.assign(static_cast<std::size_t>(std::max(0, s.session.size() - 1)), Worker{});
  std::size_t said = 0;
  const auto start = wire::Clock::now();
  while (said < s.workers.size()) {
    auto m = wire::poll(s.o.rank_timeout_s);
    if (!m) {
      if (std::chrono::duration<double>(wire::Clock::now() - start).count() > s.o.rank_timeout_s)
        throw std::runtime_error(fmt::format("mpi: only {} of {} ranks reported within {:.0f} s", said + 1,
                                             s.session.size(), s.o.rank_timeout_s));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      continue;
    }
    if (m->tag != wire::kHello || m->source < 1) continue;
    const json& b = m->body;
    if (b.contains("error"))
      throw InputError(
          fmt::format("rank {} on {}: {}", m->source, b.value("host", "?"), b.value("error", "")));
    if (b.value("fingerprint", "") != mine)
      throw InputError(fmt::format(
          "rank {} on {} built a different task graph than rank 0 (fingerprint {} vs {}): every rank must "
          "see the same study file, --preset, --set, --only, --shard and --records folders",
          m->source, b.value("host", "?"), b.value("fingerprint", ""), mine));
    Worker& w = s.workers[static_cast<std::size_t>(m->source - 1)];
    w.info = {m->source, b.value("host", "?"), b.value("pid", 0L), b.value("threads", 1), b.value("cpus", 0)};
    w.heard = wire::Clock::now();
    ++said;
  }
  std::vector<RankInfo> all{
      {0, s.self_host, detail::this_process().at("pid").get<long>(), s.o.threads, wire::cpus_allowed()}};
  for (const auto& w : s.workers) all.push_back(w.info);
  return all;
}

std::optional<json> MpiExecutor::run_elsewhere(const TaskGraph& graph, const TaskCall& call) {
  auto& s = *st_;
  if (!graph.task(call.id).heavy) return std::nullopt;
  auto p = std::make_shared<Pending>();
  p->call = call;
  p->cost = s.o.work.count(call.id) ? s.o.work.at(call.id) : 0.0;
  auto fut = p->result.get_future();
  {
    std::lock_guard lk(s.mu);
    if (!s.any_alive()) return failed_entry(kNoRankLeft);
    auto pos = std::find_if(s.queue.begin(), s.queue.end(),
                            [&](const auto& q) { return q->cost < p->cost; });  // stable among equals
    s.queue.insert(pos, p);
  }
  return fut.get();
}

void MpiExecutor::execute(const TaskGraph& graph, const std::function<void(std::size_t, int)>& attempt) {
  auto& s = *st_;
  const int threads = std::max(1, s.o.threads);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  detail::DependencyScheduler sched(graph, threads, [&](std::size_t i) {
    const int n = graph.task(i).heavy ? threads : 1;
    tbb::task_arena arena(n);
    arena.execute([&] { attempt(i, n); });
  });
  s.dispatch_until([&] { return sched.finished(); });
  sched.join();
}

}  // namespace slosh::pipeline
