// `slosh verify`: the verification harness (slosh::pipeline_verify, verify.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::app {

namespace {

struct VerifyArgs {
  std::string level = "quick", only, data = "any", out = "verify-out", shared;
  int threads = 0, skipped_exit = 0;
  bool quiet = false, force = false, list = false, no_plots = false;
};

int run_verify_command(const VerifyArgs& a) {
  namespace v = slosh::pipeline::verify;
  v::VerifyOptions o;
  o.level = v::parse_level(a.level);
  o.only = a.only;
  o.data = v::parse_data_filter(a.data);
  o.out_dir = a.out;
  o.shared_dir = a.shared;
  o.threads = a.threads;
  o.quiet = a.quiet;
  o.force = a.force;
  o.plots = !a.no_plots;
  if (a.list) {
    for (const auto& c : v::select_cases(o))
      std::printf("%-32s %-9s %s\n", c.id.c_str(), c.group.c_str(), c.title.c_str());
    return 0;
  }
  const auto report = v::run_verify(o);
  if (a.quiet) {
    // Failing rows and the summary only.
    for (const auto& c : report.cases) {
      if (c.status != v::Status::Fail) continue;
      std::printf("%s FAILED%s%s\n", c.id.c_str(), c.error.empty() ? "" : ": ", c.error.c_str());
      for (const auto& r : c.rows)
        if (r.status == v::Status::Fail) std::printf("%s\n", v::format_row(r).c_str());
    }
    std::printf("%s\n", v::summary_line(report).c_str());
  } else {
    std::printf("%s", v::format_table(report).c_str());
  }
  std::printf("wrote %s and %s\n", (o.out_dir / "verify.json").string().c_str(),
              (o.out_dir / "verify.html").string().c_str());
  std::fflush(stdout);
  const int code = v::exit_code(report);
  if (code == 0 && report.count(v::Status::Skipped) > 0) return a.skipped_exit;
  return code;
}

}  // namespace

void add_verify_commands(CLI::App& app) {
  auto args = std::make_shared<VerifyArgs>();
  auto* c = app.add_subcommand(
      "verify",
      "Verification cases: spectra against published fixtures, the analytic model against closed forms and "
      "the\n"
      "paper's Table 2, the SPH solver against the analytic model (hydrostatics, free decay, damping, "
      "harmonic\n"
      "forcing, convergence, mass, threads, checkpoint-resume, Kobe at 0.05 g and 0.6 g; full level: the\n"
      "roof force at 95 % fill). Prints a table, writes OUT/verify.json and OUT/verify.html; exits 1 if any\n"
      "case fails. Cases needing the shared data (SLOSH_SHARED_DIR or --shared) are reported as skipped "
      "when\n"
      "it is absent.\n"
      "Examples:\n"
      "  slosh verify                                  # quick level (CI; about 15 min on 2 cores)\n"
      "  slosh verify --level full --out verify-full   # finer resolutions (up to 2 h)\n"
      "  slosh verify --only 'sph.box2d*' --list       # which cases a pattern selects");
  c->add_option("--level", args->level, "quick (CI) or full (finer resolutions)")
      ->check(CLI::IsMember({"quick", "full"}))
      ->capture_default_str();
  c->add_option("--only", args->only,
                "comma-separated globs (* ?) on case ids; a word without * or ? matches ids containing it");
  c->add_option("--data", args->data,
                "any | none (only cases that need no shared data) | shared (only cases that need it)")
      ->check(CLI::IsMember({"any", "none", "shared"}))
      ->capture_default_str();
  c->add_option("--out", args->out, "output folder")->capture_default_str();
  c->add_option("--shared", args->shared,
                "folder holding records/ and spectra-reference/ (default: env "
                "SLOSH_SHARED_DIR, else ../shared next to the source tree)");
  c->add_option("--threads", args->threads, "worker threads (0 = all cores)")->capture_default_str();
  c->add_flag("--quiet", args->quiet, "print only failing rows and the summary");
  c->add_flag("--force", args->force, "rerun cases even if this same binary already ran them into OUT");
  c->add_flag("--list", args->list, "list the cases (after --only) and exit");
  c->add_flag("--no-plots", args->no_plots, "do not run gnuplot");
  c->add_option("--skipped-exit-code", args->skipped_exit,
                "exit status when nothing failed but some cases were skipped (ctest uses 77 = skipped)")
      ->capture_default_str();
  c->callback([args] {
    const int code = run_verify_command(*args);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace slosh::app
