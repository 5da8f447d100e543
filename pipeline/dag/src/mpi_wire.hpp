#pragma once
// Internal (MPI builds only): the messages between rank 0 and the workers. Every message is a JSON text
// (MPI_CHAR) sent without blocking; receipt is polled, so a dead peer never blocks the living.
#include <mpi.h>

#include <chrono>
#include <list>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace slosh::pipeline::detail::wire {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

enum Tag : int {
  kHello = 1,   ///< worker -> 0: {rank, host, pid, threads, cpus, fingerprint} or {error}
  kCall = 2,    ///< 0 -> worker: a TaskCall
  kDone = 3,    ///< worker -> 0: the task's entry (run_call)
  kBeat = 4,    ///< both ways, every beat_s: worker -> 0 carries {id, done, total, unit} while busy
  kWarn = 5,    ///< worker -> 0: {id, message}
  kCancel = 6,  ///< 0 -> worker: stop the running task (it writes its checkpoint)
  kStop = 7,    ///< 0 -> worker: leave the loop {finalize}
};

/// Sends in flight; their buffers live here until MPI completes them. Sends to a peer that died are
/// never waited for.
class Outbox {
 public:
  void send(int dest, int tag, const json& body) {
    pending_.push_back({MPI_REQUEST_NULL, body.dump()});
    auto& p = pending_.back();
    MPI_Isend(p.text.data(), static_cast<int>(p.text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD, &p.req);
  }
  void progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->req, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  /// Completes what it can within `seconds` (before MPI_Finalize).
  void drain(double seconds) {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (!pending_.empty() && Clock::now() < end) progress();
  }

 private:
  struct Pending {
    MPI_Request req;
    std::string text;
  };
  std::list<Pending> pending_;
};

struct Message {
  int source = -1, tag = 0;
  json body;
};

/// One message if one has arrived (any source, any tag), received whole within `timeout_s`; a message
/// that does not complete in time (its sender died mid-transfer) comes back with tag 0.
inline std::optional<Message> poll(double timeout_s) {
  int flag = 0;
  MPI_Message handle;
  MPI_Status st;
  MPI_Improbe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &handle, &st);
  if (!flag) return std::nullopt;
  int n = 0;
  MPI_Get_count(&st, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Request req;
  MPI_Imrecv(text.data(), n, MPI_CHAR, &handle, &req);
  const auto end = Clock::now() + std::chrono::duration<double>(timeout_s);
  int done = 0;
  while (!done && Clock::now() < end) MPI_Test(&req, &done, MPI_STATUS_IGNORE);
  Message m;
  m.source = st.MPI_SOURCE;
  if (!done) return m;
  m.tag = st.MPI_TAG;
  m.body = json::parse(text, nullptr, false);
  if (m.body.is_discarded()) m.body = json::object();
  return m;
}

/// CPUs this process may run on (its affinity mask: mpirun's binding, a cgroup cpuset).
int cpus_allowed();

}  // namespace slosh::pipeline::detail::wire
