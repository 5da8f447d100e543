// Helpers shared by the subcommands: the interrupt flag and its signal handler, output path checks.
#include <csignal>
#include <filesystem>

#include "commands.hpp"
#include "slosh/common/units.hpp"

namespace slosh::app {

namespace {

// The one process-wide flag a signal handler may touch (async-signal-safe: a lock-free atomic store).
std::atomic<bool> g_interrupted{false};

extern "C" void on_interrupt(int sig) {
  g_interrupted.store(true);
  std::signal(sig, SIG_DFL);
}

/// The path's absolute, normalised form (symbolic links resolved where they exist).
std::filesystem::path normal(const std::string& p) {
  std::error_code ec;
  auto n = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec);
  return ec ? std::filesystem::path(p).lexically_normal() : n;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec) &&
      std::filesystem::equivalent(a, b, ec))
    return true;  // also hard links and differently spelled paths
  return normal(a) == normal(b);
}

}  // namespace

std::atomic<bool>& interrupt_flag() { return g_interrupted; }

InterruptScope::InterruptScope() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

InterruptScope::~InterruptScope() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

double target_pga(const std::string& text) {
  double v = 0.0;
  try {
    v = parse_acceleration(text);
  } catch (const InputError& e) {
    throw InputError(fmt::format("--scale-pga {}: {}", text, e.what()));
  }
  if (!(v > 0.0)) throw InputError(fmt::format("--scale-pga {}: must be a positive acceleration", text));
  return v;
}

void check_output_files(const std::vector<PathArg>& inputs, const std::vector<PathArg>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& o = outputs[i];
    if (o.path.empty()) continue;
    std::error_code ec;
    if (o.path.back() == '/' || std::filesystem::is_directory(o.path, ec))
      throw InputError(fmt::format("{} {}: is a folder; give a file name (e.g. {})", o.option, o.path,
                                   (std::filesystem::path(o.path) / "out.csv").lexically_normal().string()));
    for (const auto& in : inputs)
      if (!in.path.empty() && same_file(in.path, o.path))
        throw InputError(fmt::format("{} {}: is the input {} {}; refusing to overwrite an input", o.option,
                                     o.path, in.option, in.path));
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(outputs[j].path, o.path))
        throw InputError(fmt::format("{} {} and {} {} name the same file; give two different files",
                                     outputs[j].option, outputs[j].path, o.option, o.path));
  }
}

}  // namespace slosh::app
