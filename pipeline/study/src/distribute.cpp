// `slosh study` beyond one process (distribute.hpp).
#include "distribute.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "progress.hpp"
#include "slosh/common/error.hpp"
#include "slosh/pipeline/mpi.hpp"

namespace slosh::pipeline::detail {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || v < 0 || v > 100000) return -1L;
    return v;
  };
  const long k = slash == std::string::npos ? -1 : number(text.substr(0, slash));
  const long n = slash == std::string::npos ? -1 : number(text.substr(slash + 1));
  if (k < 0 || n < 1 || k >= n)
    throw InputError(fmt::format(
        "--shard '{}': expected K/N with 0 <= K < N (K counts from 0, as SLURM_ARRAY_TASK_ID)", text));
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::vector<std::string> shard_tasks(const WorkEstimate& work, const Shard& s) {
  return balance_shares(work, s.n).at(static_cast<std::size_t>(s.k));
}

void print_shares(const WorkEstimate& work, int n, int threads, double speed, std::FILE* out) {
  const auto shares = balance_shares(work, n);
  double total = 0;
  for (const auto& [id, c] : work) total += c;
  std::fprintf(out,
               "slosh study --plan %d: %zu heavy tasks, %.3g particle-steps estimated in all (built-in "
               "estimate, from the study alone: the same on every machine); time at %.2g particle-steps/s "
               "per thread, %d thread%s per shard\n",
               n, work.size(), total, speed, threads, threads == 1 ? "" : "s");
  double longest = 0;
  for (std::size_t k = 0; k < shares.size(); ++k) {
    double sum = 0;
    for (const auto& id : shares[k]) sum += work.at(id);
    longest = std::max(longest, sum);
    std::fprintf(out, "shard %zu/%d: %zu task%s, %.3g particle-steps (%.1f %%), about %s\n", k, n,
                 shares[k].size(), shares[k].size() == 1 ? "" : "s", sum, total > 0 ? 100 * sum / total : 0.0,
                 format_duration(sum / (speed * threads)).c_str());
    for (const auto& id : shares[k]) std::fprintf(out, "  %-32s %.3g\n", id.c_str(), work.at(id));
  }
  std::fprintf(out, "all %d shards at once: about %s (the longest shard); one process: about %s\n", n,
               format_duration(longest / (speed * threads)).c_str(),
               format_duration(total / (speed * threads)).c_str());
}

int default_threads(int requested, int ranks_on_host) {
  if (requested > 0) return requested;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, ranks_on_host));
}

std::string shard_manifest(const Shard& s) { return fmt::format("manifest-shard-{}-of-{}.json", s.k, s.n); }

void print_shard_note(const Shard& s, const RunSummary& summary) {
  std::fprintf(stderr,
               "slosh study: shard %s: %zu of %zu tasks done or reused; once every shard has run, a plain "
               "`slosh study` on this --out reuses them and writes the tables and the report\n",
               s.label().c_str(), summary.count(TaskStatus::Done) + summary.count(TaskStatus::Reused),
               summary.tasks.size());
}

json shard_ran_on(const Shard& s) {
  json j = json::object();
  if (s.n > 0) j["shard"] = s.label();
  const char* job = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (job && task)
    j["slurm_job"] = std::string(job) + "_" + task;
  else if (const char* id = std::getenv("SLURM_JOB_ID"))
    j["slurm_job"] = id;
  return j;
}

namespace {

void print_roster(const std::vector<RankInfo>& ranks, const MpiSession& mpi) {
  std::set<std::string> hosts;
  for (const auto& r : ranks) hosts.insert(r.host);
  std::fprintf(stderr,
               "slosh study: MPI, %zu ranks on %zu host%s: rank 0 runs the graph and light tasks, the "
               "others the SPH runs\n",
               ranks.size(), hosts.size(), hosts.size() == 1 ? "" : "s");
  for (const auto& r : ranks) {
    std::fprintf(stderr, "  rank %d @ %s, pid %ld, %d thread%s\n", r.rank, r.host.c_str(), r.pid, r.threads,
                 r.threads == 1 ? "" : "s");
    if (r.cpus > 0 && r.cpus < r.threads)
      std::fprintf(stderr,
                   "slosh: WARNING: rank %d is bound to %d core%s but runs %d threads: start mpirun with "
                   "--bind-to none (or give each rank its cores, e.g. --map-by ppr:1:node:pe=N)\n",
                   r.rank, r.cpus, r.cpus == 1 ? "" : "s", r.threads);
  }
  if (!mpi.recovery())
    std::fprintf(stderr,
                 "  (without mpirun --enable-recovery a rank that dies ends the whole run; finished "
                 "tasks are kept and a rerun resumes)\n");
}

void print_mpi_estimate(const WorkEstimate& work, int workers, double spu, double speed) {
  if (work.empty() || workers < 1) return;
  double total = 0, longest = 0;
  for (const auto& share : balance_shares(work, workers)) {
    double sum = 0;
    for (const auto& id : share) sum += work.at(id);
    longest = std::max(longest, sum);
    total += sum;
  }
  std::fprintf(
      stderr,
      "  estimated heavy work %.3g particle-steps on %d worker rank%s: ETA %s (longest first, at the "
      "built-in %.2g particle-steps/s per thread; before reuse of finished tasks)\n",
      total, workers, workers == 1 ? "" : "s", format_duration(longest * spu).c_str(), speed);
}

void print_ranks_used(const RunSummary& s) {
  std::map<std::string, int> by;
  for (const auto& t : s.tasks)
    if (t.status == TaskStatus::Done && t.ran_on.contains("rank") && t.ran_on["rank"].get<int>() > 0)
      ++by[fmt::format("rank {} @ {}", t.ran_on["rank"].get<int>(), t.ran_on.value("host", "?"))];
  std::string line;
  for (const auto& [w, n] : by) line += fmt::format("{}{}: {}", line.empty() ? "" : ", ", w, n);
  if (!line.empty()) std::fprintf(stderr, "slosh study: heavy tasks run: %s\n", line.c_str());
}

}  // namespace

RunSummary run_study_rank0(const StudyRunOptions& o, const TaskGraph& g, const WorkEstimate& work,
                           int threads, RunOptions& ro, TerminalProgress& progress, double speed) {
  MpiSession& mpi = *o.mpi;
  MpiOptions mo;
  mo.threads = threads;
  mo.rank_timeout_s = o.rank_timeout_s;
  mo.work = work;
  mo.progress = &progress;
  mo.cancel = o.cancel;
  MpiExecutor ex(mpi, mo);
  const auto ranks = ex.handshake(g);
  if (!o.quiet) print_roster(ranks, mpi);
  ro.ran_on["rank"] = 0;
  ro.meta["mpi"] = {{"ranks", json::array()}, {"recovery", mpi.recovery()}};
  int worker_threads = 0;
  for (const auto& r : ranks) {
    ro.meta["mpi"]["ranks"].push_back(
        {{"rank", r.rank}, {"host", r.host}, {"pid", r.pid}, {"threads", r.threads}});
    if (r.rank > 0) worker_threads += r.threads;
  }
  progress.set_remote(true, 10.0);  // rank 0's stderr is mpirun's pipe: not a terminal even when shown on one
  const int workers = static_cast<int>(ranks.size()) - 1;
  const double spu = 1.0 / (speed * std::max(1, worker_threads / std::max(1, workers)));
  progress.set_plan(work, workers, spu);
  if (!o.quiet) print_mpi_estimate(work, workers, spu, speed);
  RunSummary s = run_graph(g, ex, ro);
  if (!o.quiet) print_ranks_used(s);
  if (mpi.recovery() && !s.ok())
    std::fprintf(stderr,
                 "slosh study: this run did not finish every task (exit status 1), but Open MPI's "
                 "mpirun --enable-recovery exits 0 whatever the ranks return: check this summary or "
                 "%s/manifest.json\n",
                 o.out_dir.string().c_str());
  return s;
}

int run_study_worker(const StudyRunOptions& o, const std::function<TaskGraph(int& threads)>& prepare) {
  MpiSession& mpi = *o.mpi;
  int threads = 1;
  TaskGraph g;
  try {
    g = prepare(threads);
  } catch (const std::exception& e) {
    mpi_worker_failed(mpi, e.what());  // rank 0 reports it
    return 2;
  }
  RunOptions ro;
  ro.out_dir = o.out_dir;
  ro.force = o.force;
  MpiOptions mo;
  mo.threads = threads;
  mo.rank_timeout_s = o.rank_timeout_s;
  mo.cancel = o.cancel;
  return mpi_worker(mpi, g, ro, mo);
}

}  // namespace slosh::pipeline::detail
