#pragma once
// Internal: the terminal progress printer of `slosh study` (one line per running task, throttled).
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "slosh/pipeline/dag.hpp"

namespace slosh::pipeline::detail {

class TerminalProgress final : public ProgressSink {
 public:
  TerminalProgress(bool quiet, double interval_s, std::FILE* out = stderr)
      : quiet_(quiet), interval_(interval_s), out_(out) {}
  void task_started(const std::string& id, const std::string& kind) override;
  void task_progress(const std::string& id, double done, double total, const std::string& unit) override;
  void task_finished(const std::string& id, TaskStatus status, double seconds,
                     const std::string& error) override;
  void warning(const std::string& id, const std::string& message) override;

 private:
  struct Running {
    std::chrono::steady_clock::time_point start, last_print;
    double first_done = -1;
    std::chrono::steady_clock::time_point first_time;
  };
  bool quiet_;
  double interval_;
  std::FILE* out_;
  std::mutex mu_;
  std::map<std::string, Running> running_;
};

/// "1h 02m", "4m 12s", "12s".
std::string format_duration(double seconds);

}  // namespace slosh::pipeline::detail
