#pragma once
// Each component's subcommands are registered by one function, defined in its own cmd_*.cpp.
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "slosh/common/error.hpp"

namespace slosh::app {
/// "0.5,1,2" -> {0.5, 1, 2}; an item that is not a number, or an empty list, is an InputError naming the
/// option.
inline std::vector<double> parse_list(const std::string& text, const char* option) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0')
      throw InputError(fmt::format("{} '{}': '{}' is not a number", option, text, item));
    out.push_back(v);
  }
  if (out.empty()) throw InputError(fmt::format("{}: empty list", option));
  return out;
}

void add_spectra_commands(CLI::App& app);   // spectrum, fas, record info, motion synth (cmd_spectra.cpp)
void add_analytic_commands(CLI::App& app);  // periods, analytic [masses|design]   (cmd_analytic.cpp)
void add_solver_commands(CLI::App& app);    // simulate                            (cmd_solver.cpp)
void add_pipeline_commands(CLI::App& app);  // study                               (cmd_pipeline.cpp)
void add_verify_commands(CLI::App& app);    // verify                              (cmd_verify.cpp)
}  // namespace slosh::app
