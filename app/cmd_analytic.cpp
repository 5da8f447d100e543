// Subcommands of slosh::analytic (placeholder until the component lands).
#include "commands.hpp"

namespace slosh::app {
void add_analytic_commands(CLI::App& /*app*/) {}
}  // namespace slosh::app
