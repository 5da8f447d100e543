// Subcommands of slosh::pipeline (verification harness) (placeholder until the component lands).
#include "commands.hpp"

namespace slosh::app {
void add_verify_commands(CLI::App& /*app*/) {}
}  // namespace slosh::app
