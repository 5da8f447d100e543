// slosh: seismic sloshing in liquid storage tanks. Thin driver; the work lives in the libraries.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "slosh/common/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"slosh: earthquake-induced sloshing in liquid storage tanks (SPH, analytic, spectra)"};
  app.set_version_flag("--version", std::string("slosh ") + SLOSH_VERSION);
  app.require_subcommand(1);
  slosh::app::add_spectra_commands(app);
  slosh::app::add_analytic_commands(app);
  slosh::app::add_solver_commands(app);
  slosh::app::add_pipeline_commands(app);
  slosh::app::add_verify_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const slosh::InputError& e) {
    std::fprintf(stderr, "slosh: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slosh: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
