// slosh: seismic sloshing in liquid storage tanks. Thin driver; the work lives in the libraries.
// Exit codes: 0 done, 1 a failure at run time (I/O, a failed task), 2 bad input or usage, 130 interrupted.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "slosh/common/error.hpp"

namespace {

/// Everything written to stdout reached it: a full disk or a closed pipe (> /dev/full) is a failure, not a
/// silent success with a truncated result.
int check_stdout(int rc) {
  errno = 0;
  std::cout.flush();  // std::cout writes through stdout's buffer: this is where a write fails
  const bool bad = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!bad) return rc;
  std::fprintf(stderr, "slosh: error: writing to standard output failed: %s\n",
               errno ? std::strerror(errno) : "a write error (disk full or output closed)");
  return rc == 0 ? 1 : rc;
}

/// `slosh frobnicate`: CLI11 would only say "A subcommand is required"; name the word and the commands.
void reject_unknown_command(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return;
  std::string names;
  for (const auto* c : app.get_subcommands([](CLI::App*) { return true; })) {
    if (c->get_name() == argv[1]) return;
    names += (names.empty() ? "" : ", ") + c->get_name();
  }
  throw slosh::InputError(
      fmt::format("unknown command '{}' (commands: {}; see slosh --help)", argv[1], names));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"slosh: earthquake-induced sloshing in liquid storage tanks (SPH, analytic, spectra)"};
  app.set_version_flag("--version", std::string("slosh ") + SLOSH_VERSION);
  app.require_subcommand(1);
  slosh::app::add_spectra_commands(app);
  slosh::app::add_analytic_commands(app);
  slosh::app::add_solver_commands(app);
  slosh::app::add_study_commands(app);
  slosh::app::add_verify_commands(app);
  int rc = 0;
  try {
    reject_unknown_command(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    rc = e.get_exit_code();  // a subcommand's own exit code (a failed task 1, interrupted 130)
  } catch (const CLI::Success& e) {
    rc = app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints CLI11's message; every usage error exits 2, whatever CLI11's own code
    rc = 2;
  } catch (const slosh::InputError& e) {
    std::fprintf(stderr, "slosh: error: %s\n", e.what());
    rc = 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slosh: error: %s\n", e.what());
    rc = 1;
  }
  return check_stdout(rc);
}
