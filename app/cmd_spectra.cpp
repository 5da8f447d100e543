// Subcommands of slosh::spectra (placeholder until the component lands).
#include "commands.hpp"

namespace slosh::app {
void add_spectra_commands(CLI::App& /*app*/) {}
}  // namespace slosh::app
