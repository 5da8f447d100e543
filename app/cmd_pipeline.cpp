// `slosh study`: the whole study as one command (slosh::pipeline).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "slosh/pipeline/pipeline.hpp"

namespace slosh::app {

void add_pipeline_commands(CLI::App& app) {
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
      "A second run reuses every finished task whose inputs did not change; Ctrl-C stops cleanly (SPH writes "
      "a\n"
      "checkpoint) and the next run resumes. Outputs: OUT/manifest.json, motions/, spectra/, cases/, "
      "tables/,\n"
      "plots/, report.html. Exit code: 0 all done, 1 a task failed, 2 bad input, 130 interrupted.");
  cmd->add_option("file", opt->study_file, "Study file (TOML); default: the bundled data/studies/paper.toml");
  auto preset = std::make_shared<std::string>();
  auto* preset_opt = cmd->add_option(
      "--preset,-p", *preset,
      "quick (default: all 16 cases in <= 45 min on 2 cores) | paper | smoke. Given here, the preset "
      "overrides the study file's values; left out, a value the study file gives wins over the default "
      "preset's (the bundled study always runs with quick unless another preset is given)");
  cmd->add_option("--out,-o", opt->out_dir, "Output folder (default study-out)");
  cmd->add_option("--records,-r", opt->records_dirs, "Folder to look for record files in (repeatable)");
  cmd->add_option("--only", opt->only,
                  "Run only tasks whose id matches (glob, or a substring) and their upstream");
  cmd->add_option("--threads,-j", opt->threads, "Threads in total (default: all cores)");
  cmd->add_option("--set", opt->overrides,
                  "Override a setting, KEY=VALUE in TOML syntax (repeatable), e.g. solver.dx=0.1");
  cmd->add_option("--verify", opt->verify_json,
                  "verify.json to include in the report (default OUT/verify.json if present)");
  cmd->add_flag("--force", opt->force, "Rerun every task, ignoring finished work");
  cmd->add_flag("--quiet,-q", opt->quiet, "Only warnings, failures and the final summary");
  cmd->add_flag("--dry-run", opt->dry_run, "Print the plan (task ids, SPH estimate) without running");
  cmd->callback([opt, preset, preset_opt]() {
    if (preset_opt->count() > 0) opt->preset = *preset;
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
