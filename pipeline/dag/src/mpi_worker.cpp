// The MPI session and the worker ranks' loop (mpi.hpp).
#include <sched.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "claim.hpp"
#include "mpi_wire.hpp"
#include "slosh/pipeline/mpi.hpp"

namespace slosh::pipeline {
namespace wire = detail::wire;

int wire::cpus_allowed() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 0;
  return CPU_COUNT(&set);
}

bool mpi_built() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  // Errors come back as codes: a lost peer must not abort the living (the default handler would).
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local_size_);
  // Is world rank 0 on this host? It runs light tasks only, so the SPH ranks here share the cores.
  MPI_Group world_group, node_group;
  MPI_Comm_group(MPI_COMM_WORLD, &world_group);
  MPI_Comm_group(node, &node_group);
  int zero = 0, in_node = MPI_UNDEFINED;
  MPI_Group_translate_ranks(world_group, 1, &zero, node_group, &in_node);
  MPI_Group_free(&world_group);
  MPI_Group_free(&node_group);
  MPI_Comm_free(&node);
  workers_on_host_ = std::max(1, local_size_ - (in_node != MPI_UNDEFINED ? 1 : 0));
  host_ = detail::this_process().at("host").get<std::string>();
  recovery_ = mpi_launch_from_environment().recovery;
}

void MpiSession::stop_workers() {
  if (rank_ != 0 || stopped_) return;
  stopped_ = true;
  wire::Outbox out;
  for (int r = 1; r < size_; ++r) out.send(r, wire::kStop, {{"finalize", finalize_}});
  out.drain(finalize_ ? 10.0 : 1.0);
}

MpiSession::~MpiSession() {
  stop_workers();
  if (finalize_) MPI_Finalize();
}

namespace {

/// Collects what a running task reports, for the next beat (the task runs on another thread).
class WorkerSink final : public ProgressSink {
 public:
  void task_progress(const std::string& id, double done, double total, const std::string& unit) override {
    std::lock_guard lk(mu_);
    last_ = {{"id", id}, {"done", done}, {"total", total}, {"unit", unit}};
  }
  void warning(const std::string& id, const std::string& message) override {
    std::lock_guard lk(mu_);
    warnings_.push_back({{"id", id}, {"message", message}});
  }
  json beat() {
    std::lock_guard lk(mu_);
    return last_;
  }
  std::deque<json> take_warnings() {
    std::lock_guard lk(mu_);
    return std::exchange(warnings_, {});
  }
  void reset() {
    std::lock_guard lk(mu_);
    last_ = json::object();
  }

 private:
  std::mutex mu_;
  json last_ = json::object();
  std::deque<json> warnings_;
};

/// The task a worker is running, on its own thread (the main thread keeps talking to rank 0).
struct Job {
  std::thread thread;
  std::atomic<bool> finished{false};
  json entry;
};

json hello(const MpiSession& s, const TaskGraph& g, const MpiOptions& o) {
  const json me = detail::this_process();
  return {{"rank", s.rank()},
          {"host", s.host()},
          {"pid", me.at("pid")},
          {"threads", o.threads},
          {"cpus", wire::cpus_allowed()},
          {"fingerprint", g.fingerprint()}};
}

}  // namespace

void mpi_worker_failed(MpiSession& session, const std::string& error) {
  wire::Outbox out;
  out.send(0, wire::kHello, {{"rank", session.rank()}, {"host", session.host()}, {"error", error}});
  out.drain(5.0);
}

namespace {

/// A worker's main thread: talks to rank 0 while the task runs on a Job thread.
class WorkerLoop {
 public:
  WorkerLoop(MpiSession& s, const TaskGraph& g, const RunOptions& o, const MpiOptions& mo)
      : s_(s), g_(g), mo_(mo), cancel_(mo.cancel ? *mo.cancel : own_cancel_), ro_(o) {
    ro_.progress = &sink_;
    ro_.cancel = &cancel_;
    ro_.ran_on = {{"rank", s.rank()}};
  }

  int run() {
    out_.send(0, wire::kHello, hello(s_, g_, mo_));
    heard_ = beat_ = wire::Clock::now();
    while (!stop_) {
      const bool got = receive();
      finish_job();
      for (const json& w : sink_.take_warnings()) out_.send(0, wire::kWarn, w);
      const auto now = wire::Clock::now();
      if (std::chrono::duration<double>(now - beat_).count() >= mo_.beat_s) {
        out_.send(0, wire::kBeat, job_ ? sink_.beat() : json::object());
        beat_ = now;
      }
      out_.progress();
      if (std::chrono::duration<double>(now - heard_).count() > mo_.rank_timeout_s) {
        std::fprintf(stderr, "slosh: rank %d: rank 0 silent for %.0f s: stopping\n", s_.rank(),
                     mo_.rank_timeout_s);
        s_.lost_a_rank();
        stop_job();
        return 1;
      }
      if (!got) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    stop_job();  // stopped while busy (rank 0 gave up): the task writes its checkpoint
    out_.drain(5.0);
    return 0;
  }

 private:
  bool receive() {
    bool got = false;
    while (auto m = wire::poll(mo_.rank_timeout_s)) {
      got = true;
      if (m->source != 0 || m->tag == 0) continue;
      heard_ = wire::Clock::now();
      if (m->tag == wire::kCall && !job_) {
        start_job(TaskCall::from_json(m->body));
      } else if (m->tag == wire::kCancel) {
        cancel_.store(true);
      } else if (m->tag == wire::kStop) {
        if (!m->body.value("finalize", true)) s_.lost_a_rank();
        stop_ = true;
      }
    }
    return got;
  }

  void start_job(const TaskCall& call) {
    job_ = std::make_unique<Job>();
    sink_.reset();
    job_->thread = std::thread([this, call, j = job_.get()] {
      try {
        tbb::task_arena arena(std::max(1, call.threads));
        arena.execute([&] { j->entry = run_call(g_, call, ro_); });
      } catch (const std::exception& e) {  // not the task's failure (run_call records those): a bad call
        j->entry = {{"status", "failed"}, {"error", fmt::format("rank {}: {}", s_.rank(), e.what())}};
      }
      j->finished.store(true);
    });
  }

  void finish_job() {
    if (!job_ || !job_->finished.load()) return;
    job_->thread.join();
    out_.send(0, wire::kDone, job_->entry);
    job_.reset();
  }

  void stop_job() {
    if (!job_) return;
    cancel_.store(true);
    job_->thread.join();
    job_.reset();
  }

  MpiSession& s_;
  const TaskGraph& g_;
  const MpiOptions& mo_;
  std::atomic<bool> own_cancel_{false};
  std::atomic<bool>& cancel_;
  RunOptions ro_;
  WorkerSink sink_;
  wire::Outbox out_;
  std::unique_ptr<Job> job_;
  wire::Clock::time_point heard_, beat_;
  bool stop_ = false;
};

}  // namespace

int mpi_worker(MpiSession& session, const TaskGraph& graph, const RunOptions& options,
               const MpiOptions& mpi_options) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                            static_cast<std::size_t>(std::max(1, mpi_options.threads)));
  WorkerLoop loop(session, graph, options, mpi_options);
  return loop.run();
}

}  // namespace slosh::pipeline
