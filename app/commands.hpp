#pragma once
// Each component's subcommands are registered by one function, defined in its own cmd_*.cpp.
#include <atomic>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "slosh/common/error.hpp"

namespace slosh::app {
/// The process's one interrupt flag: set by the SIGINT/SIGTERM handler that InterruptScope installs,
/// polled by the SPH solver (which then writes a checkpoint and stops) and by the study's task runner.
std::atomic<bool>& interrupt_flag();

/// Installs the SIGINT/SIGTERM handler for its lifetime; a second signal kills at once (default action).
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// A path given on the command line, with the option that gave it ("--out").
struct PathArg {
  std::string option, path;
};
/// Refuses (InputError naming the options) an output file that is an existing folder or ends in '/', or
/// that is the same file as one of the inputs or as another output. Empty paths are ignored.
void check_output_files(const std::vector<PathArg>& inputs, const std::vector<PathArg>& outputs);

/// A --scale-pga value in m/s^2: a positive acceleration (0 would erase the record, a negative one flip its
/// sign).
double target_pga(const std::string& text);

void add_spectra_commands(CLI::App& app);   // spectrum, fas, record info, motion synth (cmd_spectra.cpp)
void add_analytic_commands(CLI::App& app);  // periods, analytic [masses|design]   (cmd_analytic.cpp)
void add_solver_commands(CLI::App& app);    // simulate                            (cmd_solver.cpp)
void add_study_commands(CLI::App& app);     // study                               (cmd_study.cpp)
void add_verify_commands(CLI::App& app);    // verify                              (cmd_verify.cpp)
}  // namespace slosh::app
