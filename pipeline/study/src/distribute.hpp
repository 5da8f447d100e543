#pragma once
// Internal: `slosh study` beyond one process: job-array shares (--shard K/N, --plan N), thread defaults
// for MPI ranks, and the worker ranks' side of `mpirun -n N slosh study`.
#include <cstdio>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "progress.hpp"
#include "slosh/pipeline/dag.hpp"
#include "slosh/pipeline/pipeline.hpp"

namespace slosh::pipeline::detail {

struct Shard {
  int k = 0, n = 0;  ///< share k (0-based) of n; n = 0: not a shard run
  std::string label() const { return std::to_string(k) + "/" + std::to_string(n); }
};
/// "K/N" with 0 <= K < N (K as SLURM_ARRAY_TASK_ID counts); InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);

/// The heavy task ids of share s (balance_shares over the work estimate).
std::vector<std::string> shard_tasks(const WorkEstimate& work, const Shard& s);

/// --plan N: the N shares, their tasks, estimated work and time at `threads` threads each.
void print_shares(const WorkEstimate& work, int n, int threads, double speed_per_thread, std::FILE* out);

/// --threads, else this host's cores divided by the ranks on it (at least 1).
int default_threads(int requested, int ranks_on_host);

/// The manifest of a shard run ("manifest-shard-K-of-N.json": shards running at once never share one).
std::string shard_manifest(const Shard& s);

/// After a shard run: what it did and that the merge run writes the tables and report.
void print_shard_note(const Shard& s, const RunSummary& summary);

/// Where this process runs, beyond host and pid: the shard and the Slurm job element, if any.
json shard_ran_on(const Shard& s);

/// Rank 0 of `mpirun slosh study`: the handshake, the roster, run_graph() on an MpiExecutor, which rank
/// ran what. `speed` is the built-in particle-steps per second per thread (for the ETA).
RunSummary run_study_rank0(const StudyRunOptions& o, const TaskGraph& g, const WorkEstimate& work,
                           int threads, RunOptions& ro, TerminalProgress& progress, double speed);

/// A worker rank of `mpirun slosh study`: builds the same graph as rank 0 (`prepare` gives it) and serves
/// rank 0's calls. Returns the exit code.
int run_study_worker(const StudyRunOptions& o, const std::function<TaskGraph(int& threads)>& prepare);

}  // namespace slosh::pipeline::detail
