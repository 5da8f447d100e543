#pragma once
// A task graph over MPI ranks (dag.hpp, "Executors and other machines"): `mpirun -n N slosh study ...`.
// Every rank builds the same graph. Rank 0 runs run_graph() with an MpiExecutor: light tasks run on rank 0,
// each heavy task's call goes to an idle rank, longest first (by the WorkEstimate), and that rank's
// mpi_worker() runs it with all its threads on the shared OUT and returns the task's entry. Ranks report
// progress every second, which doubles as a heartbeat: a rank that falls silent for rank_timeout_s, or
// whose process is gone (same host), is lost, its task failed ("rerun to resume from its checkpoint"),
// and the others go on. Open MPI ends the whole job when a rank dies unless mpirun has --enable-recovery.
//
// Built with SLOSH_MPI (CMake option, ON when MPI is found). Without it, mpi_built() is false, MpiSession
// throws, and `slosh study` refuses to run as one of several ranks (each would run the whole study).
//
//   slosh::pipeline::MpiSession mpi;  // MPI_Init_thread
//   if (mpi.rank() == 0) { MpiExecutor ex(mpi, {...}); run_graph(g, ex, ro); }
//   else mpi_worker(mpi, g, ro, {...});
#include <atomic>
#include <memory>
#include <optional>
#include <string>

#include "slosh/pipeline/dag.hpp"

namespace slosh::pipeline {

/// This process as the launcher described it (OMPI_COMM_WORLD_*, PMIX_RANK, PMI_RANK/PMI_SIZE).
struct MpiLaunch {
  bool launched = false;  ///< started by mpirun/srun as one of `size` ranks
  int size = 1;
  int rank = 0;
  bool recovery = false;  ///< Open MPI's mpirun --enable-recovery: a dead rank does not end the job
};
MpiLaunch mpi_launch_from_environment();

/// Whether this build has MPI (SLOSH_MPI).
bool mpi_built();

/// MPI_Init_thread (MPI_THREAD_FUNNELED: only the thread that made the session calls MPI) and, on
/// destruction, stop messages to the workers (rank 0) and MPI_Finalize, unless a rank was lost (Open MPI
/// 4.1's MPI_Finalize can then hang: the process exits without it).
class MpiSession {
 public:
  MpiSession();  ///< throws std::runtime_error if !mpi_built()
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  const std::string& host() const { return host_; }
  int ranks_on_host() const { return local_size_; }
  /// Ranks on this host other than rank 0 (at least 1): they share its cores for the SPH runs.
  int workers_on_host() const { return workers_on_host_; }
  bool recovery() const { return recovery_; }
  /// A peer died: skip MPI_Finalize.
  void lost_a_rank() { finalize_ = false; }
  /// Rank 0: tells every worker to stop (once; also done by the destructor).
  void stop_workers();

 private:
  int rank_ = 0, size_ = 1, local_size_ = 1, workers_on_host_ = 1;
  std::string host_;
  bool recovery_ = false, finalize_ = true, stopped_ = false;
};

struct MpiOptions {
  int threads = 1;              ///< this rank's threads
  double rank_timeout_s = 120;  ///< a rank silent this long is lost
  double beat_s = 1.0;          ///< progress / heartbeat interval
  WorkEstimate work;            ///< heavy tasks are handed out longest first
  ProgressSink* progress = nullptr;
  std::atomic<bool>* cancel = nullptr;
};

/// One line per rank: host, pid, threads (filled by MpiExecutor::handshake()).
struct RankInfo {
  int rank = 0;
  std::string host;
  long pid = 0;
  int threads = 1, cpus = 0;  ///< cpus: in its affinity mask
};

/// Rank 0's executor.
class MpiExecutor final : public Executor {
 public:
  MpiExecutor(MpiSession& session, MpiOptions options);
  ~MpiExecutor() override;
  /// Waits for every worker's hello; throws InputError when a rank failed to build the graph or built a
  /// different one (another study file, --set, --only or records folder on that host).
  std::vector<RankInfo> handshake(const TaskGraph& graph);
  void execute(const TaskGraph& graph, const std::function<void(std::size_t, int)>& attempt) override;
  std::optional<json> run_elsewhere(const TaskGraph& graph, const TaskCall& call) override;

 private:
  struct State;
  std::unique_ptr<State> st_;
};

/// A worker rank: says hello, then runs the calls rank 0 sends until told to stop. Returns 0, or 1 when
/// rank 0 fell silent.
int mpi_worker(MpiSession& session, const TaskGraph& graph, const RunOptions& options,
               const MpiOptions& mpi_options);
/// A worker rank that could not build the graph: tells rank 0 why (it reports it and stops the run).
void mpi_worker_failed(MpiSession& session, const std::string& error);

}  // namespace slosh::pipeline
