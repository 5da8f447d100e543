#pragma once
// `slosh study`: a study file -> a TaskGraph of stages (motions, spectra, periods, analytic, SPH,
// comparisons, tables, plots, report) -> run on the LocalExecutor, or over MPI ranks (mpi.hpp), or as one
// share of a job array (--shard) -> OUT/ (docs/study.md section 4).
//
// Example:
//   slosh::pipeline::StudyRunOptions o;
//   o.out_dir = "study-out";
//   o.records_dirs = {"../shared/records"};
//   int rc = slosh::pipeline::run_study(o);   // 0 when every task succeeded
#include <atomic>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "slosh/pipeline/dag.hpp"
#include "slosh/pipeline/study.hpp"

namespace slosh::pipeline {

class MpiSession;

struct StudyRunOptions {
  std::filesystem::path study_file;    ///< "" = the bundled data/studies/paper.toml
  std::optional<std::string> preset;   ///< --preset (see StudyOptions::preset); the bundled study: quick
  std::vector<std::string> overrides;  ///< --set KEY=VALUE
  std::filesystem::path out_dir = "study-out";
  std::vector<std::filesystem::path> records_dirs;  ///< --records DIR
  std::string only;                                 ///< --only PATTERN (task ids, glob or substring)
  int threads = 0;                                  ///< 0 = all cores
  bool force = false;
  bool quiet = false;
  bool dry_run = false;                 ///< print the plan (tasks, estimate) and stop
  std::filesystem::path verify_json;    ///< "" = OUT/verify.json when present
  std::atomic<bool>* cancel = nullptr;  ///< set by the CLI's SIGINT handler
  std::string argv0;                    ///< to find the bundled study relative to the executable
  std::string shard;              ///< --shard K/N: only the K-th (from 0) of N shares of the heavy tasks
  int plan_shares = 0;            ///< --plan N: print the N shares and stop
  double rank_timeout_s = 120.0;  ///< MPI: a rank silent this long is lost (its task fails)
  MpiSession* mpi = nullptr;      ///< set when launched as one of several MPI ranks (mpi.hpp)
};

/// The bundled study: the source tree's data/studies/paper.toml (compiled-in path), else relative to the
/// executable (../../data, ../share/slosh). Throws InputError if none exists.
std::filesystem::path bundled_study(const std::string& argv0);

/// The whole graph of a study (exposed for tests and for other executors).
TaskGraph build_study_graph(const Study& study, const std::vector<std::filesystem::path>& records_dirs,
                            const std::filesystem::path& verify_json, int threads);

/// Parses, plans, runs and summarises. Returns the exit code (0 ok, 1 if any task failed or was skipped,
/// 130 if interrupted). Bad input throws InputError before anything runs.
int run_study(const StudyRunOptions& options);

}  // namespace slosh::pipeline
