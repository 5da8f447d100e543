#pragma once
// Each component's subcommands are registered by one function, defined in its own cmd_*.cpp.
#include <CLI/CLI.hpp>

namespace slosh::app {
void add_spectra_commands(CLI::App& app);   // spectrum, fas, record info, motion synth (cmd_spectra.cpp)
void add_analytic_commands(CLI::App& app);  // periods, analytic [masses|design]   (cmd_analytic.cpp)
void add_solver_commands(CLI::App& app);    // simulate                            (cmd_solver.cpp)
void add_pipeline_commands(CLI::App& app);  // study                               (cmd_pipeline.cpp)
void add_verify_commands(CLI::App& app);    // verify                              (cmd_verify.cpp)
}  // namespace slosh::app
