// Terminal progress: a line when a long task starts, a throttled line per running task with its simulated
// time and ETA, a line when any task ends; quiet mode keeps only warnings and failures.
#include "progress.hpp"

#include <cmath>

#include <fmt/format.h>

namespace slosh::pipeline::detail {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h {:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m {:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

void TerminalProgress::task_started(const std::string& id, const std::string& kind) {
  std::lock_guard lk(mu_);
  const auto now = std::chrono::steady_clock::now();
  running_[id] = {now, now, -1, now};
  if (!quiet_ && (kind == "sph" || kind == "freedecay")) {
    std::fprintf(out_, "  start   %s\n", id.c_str());
    std::fflush(out_);
  }
}

void TerminalProgress::task_progress(const std::string& id, double done, double total,
                                     const std::string& unit) {
  if (quiet_) return;
  std::lock_guard lk(mu_);
  auto it = running_.find(id);
  if (it == running_.end()) return;
  auto& r = it->second;
  const auto now = std::chrono::steady_clock::now();
  if (r.first_done < 0) r.first_done = done, r.first_time = now;
  if (std::chrono::duration<double>(now - r.last_print).count() < interval_) return;
  r.last_print = now;
  // ETA from this process's rate (a resumed run starts part-way).
  const double el = std::chrono::duration<double>(now - r.first_time).count();
  const double rate = el > 0 ? (done - r.first_done) / el : 0;
  const double eta = rate > 0 ? (total - done) / rate : -1.0;
  std::fprintf(out_, "  running %-28s %s = %7.2f / %.2f %s (%3.0f %%)  elapsed %s  ETA %s\n", id.c_str(),
               unit == "s" ? "t" : unit.c_str(), done, total, unit.c_str(),
               total > 0 ? 100 * done / total : 0.0,
               format_duration(std::chrono::duration<double>(now - r.start).count()).c_str(),
               format_duration(eta).c_str());
  std::fflush(out_);
}

void TerminalProgress::task_finished(const std::string& id, TaskStatus status, double seconds,
                                     const std::string& error) {
  std::lock_guard lk(mu_);
  running_.erase(id);
  const bool bad =
      status == TaskStatus::Failed || status == TaskStatus::Skipped || status == TaskStatus::Cancelled;
  if (quiet_ && !(status == TaskStatus::Failed)) return;
  if (status == TaskStatus::Cancelled && error.rfind("not started", 0) == 0)
    return;  // counted in the summary
  if (status == TaskStatus::Reused) {
    std::fprintf(out_, "  reused  %s\n", id.c_str());
  } else if (bad) {
    std::fprintf(out_, "  %-7s %s: %s\n", to_string(status).c_str(), id.c_str(), error.c_str());
  } else {
    std::fprintf(out_, "  done    %-28s %s\n", id.c_str(), format_duration(seconds).c_str());
  }
  std::fflush(out_);
}

void TerminalProgress::warning(const std::string& id, const std::string& message) {
  std::lock_guard lk(mu_);
  std::fprintf(stderr, "slosh: WARNING (%s): %s\n", id.c_str(), message.c_str());
  std::fflush(stderr);
}

}  // namespace slosh::pipeline::detail
