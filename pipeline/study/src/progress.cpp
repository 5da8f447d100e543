// Terminal progress: a line when a long task starts (and on which rank), a throttled line per running task
// with its simulated time, its ETA and the ETA of all the heavy work, a line when any task ends; quiet mode
// keeps only warnings and failures.
#include "progress.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <fmt/format.h>

namespace slosh::pipeline::detail {

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h {:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m {:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

void TerminalProgress::set_plan(WorkEstimate work, int slots, double seconds_per_unit) {
  std::lock_guard lk(mu_);
  work_ = std::move(work);
  slots_ = std::max(1, slots);
  seed_spu_ = seconds_per_unit;
}

void TerminalProgress::task_started(const std::string& id, const std::string& kind) {
  std::lock_guard lk(mu_);
  const auto now = Clock::now();
  running_[id] = {now, now, -1, 0, 0, now, ""};
  if (!quiet_ && (kind == "sph" || kind == "freedecay") && !remote_) {
    std::fprintf(out_, "  start   %s\n", id.c_str());
    std::fflush(out_);
  }
}

void TerminalProgress::task_placed(const std::string& id, const json& where) {
  std::lock_guard lk(mu_);
  const auto now = Clock::now();
  auto& r = running_[id];
  r = {now,
       now,
       -1,
       0,
       0,
       now,
       fmt::format("rank {} @ {}", where.value("rank", -1), where.value("host", "?"))};
  if (quiet_) return;
  const int threads = where.value("threads", 1);
  std::fprintf(out_, "  start   %-28s on %s (pid %ld, %d thread%s)\n", id.c_str(), r.where.c_str(),
               where.value("pid", 0L), threads, threads == 1 ? "" : "s");
  std::fflush(out_);
}

double TerminalProgress::task_eta(const Running& r, Clock::time_point now) const {
  // From this process's rate (a resumed run starts part-way).
  const double el = std::chrono::duration<double>(now - r.first_time).count();
  const double rate = el > 0 && r.first_done >= 0 ? (r.done - r.first_done) / el : 0;
  return rate > 0 ? (r.total - r.done) / rate : -1.0;
}

double TerminalProgress::overall_eta(Clock::time_point now) const {
  if (work_.empty()) return -1.0;
  // Seconds per unit of estimated work: measured by this run's heavy tasks, else the built-in speed.
  double sec = measured_s_, units = measured_units_;
  for (const auto& [id, r] : running_)
    if (work_.count(id) && r.total > 0 && r.done > 0.05 * r.total) {
      const double el = std::chrono::duration<double>(now - r.start).count();
      sec += el * r.total / r.done;
      units += work_.at(id);
    }
  const double spu = units > 0 ? sec / units : seed_spu_;
  if (!(spu > 0)) return -1.0;
  // Greedy list schedule of what is left on the slots, longest first: the time the last one ends.
  std::vector<double> free_at;
  std::vector<double> pending;
  for (const auto& [id, cost] : work_) {
    if (finished_.count(id)) continue;
    auto it = running_.find(id);
    if (it == running_.end() || (remote_ && it->second.where.empty())) {  // not started, or queued for a rank
      pending.push_back(cost * spu);
      continue;
    }
    const double eta = task_eta(it->second, now);
    const double el = std::chrono::duration<double>(now - it->second.start).count();
    free_at.push_back(eta >= 0 ? eta : std::max(0.0, cost * spu - el));
  }
  while (static_cast<int>(free_at.size()) < slots_) free_at.push_back(0.0);
  std::sort(pending.begin(), pending.end(), std::greater<>());
  for (double p : pending) {
    auto it = std::min_element(free_at.begin(), free_at.end());
    *it += p;
  }
  return *std::max_element(free_at.begin(), free_at.end());
}

void TerminalProgress::task_progress(const std::string& id, double done, double total,
                                     const std::string& unit) {
  if (quiet_) return;
  std::lock_guard lk(mu_);
  auto it = running_.find(id);
  if (it == running_.end()) return;
  auto& r = it->second;
  const auto now = Clock::now();
  if (r.first_done < 0) r.first_done = done, r.first_time = now;
  r.done = done, r.total = total;
  if (remote_) return print_ranks(now);
  if (std::chrono::duration<double>(now - r.last_print).count() < interval_) return;
  r.last_print = now;
  const std::string at = r.where.empty() ? "" : " [" + r.where + "]";
  const double all = overall_eta(now);
  const std::string eta_all = all >= 0 ? "  all heavy work: ETA " + format_duration(all) : "";
  std::fprintf(out_, "  running %-28s%s %s = %7.2f / %.2f %s (%3.0f %%)  elapsed %s  ETA %s%s\n", id.c_str(),
               at.c_str(), unit == "s" ? "t" : unit.c_str(), done, total, unit.c_str(),
               total > 0 ? 100 * done / total : 0.0,
               format_duration(std::chrono::duration<double>(now - r.start).count()).c_str(),
               format_duration(task_eta(r, now)).c_str(), eta_all.c_str());
  std::fflush(out_);
}

void TerminalProgress::print_ranks(Clock::time_point now) {
  // Heavy tasks on many ranks: one line for all of them, at most every interval.
  if (std::chrono::duration<double>(now - last_ranks_).count() < interval_) return;
  last_ranks_ = now;
  std::string list;
  int shown = 0, busy = 0;
  for (const auto& [id, r] : running_) {
    if (r.where.empty()) continue;
    ++busy;
    if (++shown > 4) continue;
    list += fmt::format("{}{} {:.0f} % ({})", list.empty() ? "" : ", ", id,
                        r.total > 0 ? 100 * r.done / r.total : 0.0, r.where.substr(0, r.where.find(" @ ")));
  }
  if (busy > 4) list += fmt::format(", +{} more", busy - 4);
  std::size_t done = 0;
  for (const auto& [id, c] : work_) done += finished_.count(id);
  const double all = overall_eta(now);
  std::fprintf(out_, "  ranks   %zu/%zu heavy tasks finished, %d running: %s; ETA of all heavy work %s\n",
               done, work_.size(), busy, list.c_str(), format_duration(all).c_str());
  std::fflush(out_);
}

void TerminalProgress::task_finished(const std::string& id, TaskStatus status, double seconds,
                                     const std::string& error) {
  std::lock_guard lk(mu_);
  std::string where;
  if (auto it = running_.find(id); it != running_.end()) {
    where = it->second.where;
    running_.erase(it);
  }
  finished_.insert(id);
  if (status == TaskStatus::Done && work_.count(id) && seconds > 0) {
    measured_s_ += seconds;
    measured_units_ += work_.at(id);
  }
  const bool bad =
      status == TaskStatus::Failed || status == TaskStatus::Skipped || status == TaskStatus::Cancelled;
  if (quiet_ && !(status == TaskStatus::Failed)) return;
  if (status == TaskStatus::Cancelled && error.rfind("not started", 0) == 0)
    return;  // counted in the summary
  const std::string at = where.empty() ? "" : " on " + where;
  if (status == TaskStatus::Reused) {
    std::fprintf(out_, "  reused  %s\n", id.c_str());
  } else if (bad) {
    std::fprintf(out_, "  %-7s %s: %s\n", to_string(status).c_str(), id.c_str(), error.c_str());
  } else {
    std::fprintf(out_, "  done    %-28s %s%s\n", id.c_str(), format_duration(seconds).c_str(), at.c_str());
  }
  std::fflush(out_);
}

void TerminalProgress::warning(const std::string& id, const std::string& message) {
  std::lock_guard lk(mu_);
  std::fprintf(stderr, "slosh: WARNING (%s): %s\n", id.c_str(), message.c_str());
  std::fflush(stderr);
}

}  // namespace slosh::pipeline::detail
