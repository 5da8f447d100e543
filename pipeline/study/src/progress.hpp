#pragma once
// Internal: the terminal progress printer of `slosh study` (one line per running task, throttled, with
// the rank it runs on and the ETA of all the heavy work).
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include "slosh/pipeline/dag.hpp"

namespace slosh::pipeline::detail {

class TerminalProgress final : public ProgressSink {
 public:
  TerminalProgress(bool quiet, double interval_s, std::FILE* out = stderr)
      : quiet_(quiet), interval_(interval_s), out_(out) {}
  /// The heavy work of this run and how many heavy tasks run at once (ranks, or local slots), for the
  /// ETA over all of it; `seconds_per_unit` is the built-in speed until tasks of this run measure it.
  void set_plan(WorkEstimate work, int slots, double seconds_per_unit);
  /// Heavy tasks go to other processes (ranks): their "start" line is printed when they are placed, and
  /// instead of a line per running task, one line for all ranks every `interval_s`.
  void set_remote(bool remote, double interval_s) {
    remote_ = remote;
    interval_ = interval_s;
  }
  void task_started(const std::string& id, const std::string& kind) override;
  void task_placed(const std::string& id, const json& where) override;
  void task_progress(const std::string& id, double done, double total, const std::string& unit) override;
  void task_finished(const std::string& id, TaskStatus status, double seconds,
                     const std::string& error) override;
  void warning(const std::string& id, const std::string& message) override;

 private:
  using Clock = std::chrono::steady_clock;
  struct Running {
    Clock::time_point start, last_print;
    double first_done = -1, done = 0, total = 0;
    Clock::time_point first_time;
    std::string where;  ///< "rank 2 @ node7" ("" = here)
  };
  double task_eta(const Running& r, Clock::time_point now) const;  // s, -1 if unknown
  double overall_eta(Clock::time_point now) const;                 // s, -1 if unknown
  void print_ranks(Clock::time_point now);                         // with mu_ held

  bool quiet_;
  double interval_;
  std::FILE* out_;
  bool remote_ = false;
  std::mutex mu_;
  std::map<std::string, Running> running_;
  WorkEstimate work_;
  std::set<std::string> finished_;
  int slots_ = 1;
  Clock::time_point last_ranks_ = Clock::now();
  double seed_spu_ = 0, measured_s_ = 0, measured_units_ = 0;
};

/// "1h 02m", "4m 12s", "12s".
std::string format_duration(double seconds);

}  // namespace slosh::pipeline::detail
