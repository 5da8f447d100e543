// Subcommands of slosh::solver (placeholder until the component lands).
#include "commands.hpp"

namespace slosh::app {
void add_solver_commands(CLI::App& /*app*/) {}
}  // namespace slosh::app
