// DependencyScheduler (scheduler.hpp).
#include "scheduler.hpp"

#include <utility>

namespace slosh::pipeline::detail {

DependencyScheduler::DependencyScheduler(const TaskGraph& graph, int light_threads,
                                         std::function<void(std::size_t)> run)
    : g_(graph), run_(std::move(run)), waiting_(graph.size()), users_(graph.size()) {
  for (std::size_t i = 0; i < g_.size(); ++i)
    for (std::size_t d : g_.dep_indices(i)) {
      ++waiting_[i];
      users_[d].push_back(i);
    }
  {
    std::lock_guard lk(mu_);
    for (std::size_t i = 0; i < g_.size(); ++i)
      if (waiting_[i] == 0) ready(i);
  }
  for (int k = 0; k < std::max(1, light_threads); ++k) pool_.emplace_back([this] { light_loop(); });
}

DependencyScheduler::~DependencyScheduler() {
  try {
    join();
  } catch (...) {
    // join() was not called by the owner; the error has nowhere to go from a destructor.
  }
}

bool DependencyScheduler::finished() {
  std::lock_guard lk(mu_);
  return done_ == g_.size();
}

void DependencyScheduler::ready(std::size_t i) {
  if (!g_.task(i).heavy) {
    light_.push_back(i);
    cv_.notify_one();
    return;
  }
  heavy_.emplace_back([this, i] { run_one(i); });
}

void DependencyScheduler::run_one(std::size_t i) {
  try {
    run_(i);
  } catch (...) {
    std::lock_guard lk(mu_);
    if (!error_) error_ = std::current_exception();
  }
  complete(i);
}

void DependencyScheduler::complete(std::size_t i) {
  std::lock_guard lk(mu_);
  ++done_;
  for (std::size_t u : users_[i])
    if (--waiting_[u] == 0) ready(u);
  if (done_ == g_.size()) cv_.notify_all();
}

void DependencyScheduler::light_loop() {
  for (;;) {
    std::size_t i = 0;
    {
      std::unique_lock lk(mu_);
      cv_.wait(lk, [&] { return !light_.empty() || done_ == g_.size(); });
      if (light_.empty()) return;
      i = light_.front();
      light_.pop_front();
    }
    run_one(i);
  }
}

void DependencyScheduler::join() {
  for (auto& t : pool_)
    if (t.joinable()) t.join();
  // Heavy threads are only started under mu_ and all have finished once done_ == size.
  std::vector<std::thread> heavy;
  {
    std::lock_guard lk(mu_);
    heavy.swap(heavy_);
  }
  for (auto& t : heavy)
    if (t.joinable()) t.join();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

}  // namespace slosh::pipeline::detail
