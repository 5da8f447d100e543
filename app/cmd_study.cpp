// `slosh study`: the whole study as one command (slosh::pipeline_study).
#include <cstdio>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "slosh/pipeline/mpi.hpp"
#include "slosh/pipeline/pipeline.hpp"

namespace slosh::app {

void add_study_commands(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("study", "Run a whole study: every tank x fill x motion, tables, plots, report");
  auto opt = std::make_shared<pipeline::StudyRunOptions>();
  cmd->footer(
      "Examples:\n"
      "  slosh study --out study-out                                   # the bundled study, preset quick\n"
      "  slosh study --records ../shared/records --out study-out       # with the real Kobe and Northridge "
      "records\n"
      "  slosh study data/studies/paper.toml --preset paper --out paper-out\n"
      "  slosh study --preset smoke --quiet --out /tmp/smoke           # a few minutes, for CI\n"
      "  slosh study --set solver.dx=0.12 --set solver.window=15 --only 'sph/rect-67-*'\n"
      "  mpirun --bind-to none -n 17 slosh study --preset paper --out /shared/paper-out   # 16 SPH ranks\n"
      "  slosh study --plan 4; slosh study --shard 2/4 --out /shared/o; slosh study --out /shared/o\n"
      "A second run reuses every finished task whose inputs did not change; Ctrl-C stops cleanly (SPH writes "
      "a\n"
      "checkpoint) and the next run resumes. Outputs: OUT/manifest.json, motions/, spectra/, cases/, "
      "tables/,\n"
      "plots/, report.html. Exit code: 0 all done, 1 a task failed, 2 bad input, 130 interrupted.\n" +
      std::string(pipeline::mpi_built() ? "This build has the MPI executor (mpirun -n N slosh study: rank 0 "
                                          "runs the graph, the other ranks the SPH cases)."
                                        : "This build has no MPI executor (SLOSH_MPI off or no MPI found): "
                                          "use --shard K/N for clusters."));
  cmd->add_option("file", opt->study_file, "Study file (TOML); default: the bundled data/studies/paper.toml");
  auto preset = std::make_shared<std::string>();
  auto* preset_opt = cmd->add_option(
      "--preset,-p", *preset,
      "quick (default: all 16 cases in <= 45 min on 2 cores, accurate formulation) | quick-paper | paper | "
      "smoke | paper-accurate (docs/study.md). Given here, the preset "
      "overrides the study file's values; left out, a value the study file gives wins over the default "
      "preset's (the bundled study always runs with quick unless another preset is given)");
  cmd->add_option("--out,-o", opt->out_dir, "Output folder (default study-out)");
  cmd->add_option("--records,-r", opt->records_dirs, "Folder to look for record files in (repeatable)");
  cmd->add_option("--only", opt->only,
                  "Run only tasks whose id matches (glob, or a substring) and their upstream");
  cmd->add_option(
      "--threads,-j", opt->threads,
      "Threads in total (default: all cores; under mpirun, per rank: its host's cores / the SPH ranks "
      "there, rank 0 not counted)");
  cmd->add_option("--shard", opt->shard,
                  "Run only share K of N (K = 0..N-1, e.g. $SLURM_ARRAY_TASK_ID/N) of the heavy tasks, "
                  "cost-balanced; a final plain run on the same --out reuses them and writes the tables");
  cmd->add_option("--plan", opt->plan_shares, "Print the N shares --shard K/N would run, then stop")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--rank-timeout", opt->rank_timeout_s,
                  "Under mpirun: seconds of silence after which a rank is lost and its task failed (default "
                  "120)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--set", opt->overrides,
                  "Override a setting, KEY=VALUE in TOML syntax (repeatable), e.g. solver.dx=0.1");
  cmd->add_option("--verify", opt->verify_json,
                  "verify.json to include in the report (default OUT/verify.json if present)");
  cmd->add_flag("--force", opt->force, "Rerun every task, ignoring finished work");
  cmd->add_flag("--quiet,-q", opt->quiet, "Only warnings, failures and the final summary");
  cmd->add_flag("--dry-run", opt->dry_run, "Print the plan (task ids, SPH estimate) without running");
  cmd->callback([opt, preset, preset_opt]() {
    if (preset_opt->count() > 0) opt->preset = *preset;
    // Started by mpirun / srun as one of several ranks: the study runs over MPI (mpi.hpp).
    const auto launch = pipeline::mpi_launch_from_environment();
    std::optional<pipeline::MpiSession> mpi;
    if (launch.launched && launch.size != 1) {
      if (!pipeline::mpi_built()) {
        if (launch.rank != 0) throw CLI::RuntimeError(2);
        throw InputError(
            "started as one of several MPI ranks, but this slosh was built without MPI (SLOSH_MPI=OFF or no "
            "MPI found): every rank would run the whole study. Install libopenmpi-dev and rebuild, or run "
            "job-array shards (slosh study --shard K/N)");
      }
      if (!opt->shard.empty()) {
        if (launch.rank != 0) throw CLI::RuntimeError(2);
        throw InputError(
            "--shard K/N splits the study over job-array elements; under mpirun rank 0 already "
            "hands the cases to the ranks: give one or the other");
      }
      mpi.emplace();
      if (mpi->size() > 1) opt->mpi = &*mpi;
    }
    opt->cancel = &interrupt_flag();
    int rc = 0;
    {
      InterruptScope on_signal;
      rc = pipeline::run_study(*opt);
    }
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace slosh::app
