// Subcommands of slosh::pipeline (placeholder until the component lands).
#include "commands.hpp"

namespace slosh::app {
void add_pipeline_commands(CLI::App& /*app*/) {}
}  // namespace slosh::app
