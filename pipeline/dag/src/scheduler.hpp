#pragma once
// Internal: a dependency scheduler on plain threads, for executors whose heavy tasks mostly wait for
// another process (MpiExecutor): light tasks run on a small pool, each heavy task on a thread of its own,
// so waiting heavy tasks never hold the threads the light ones need.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "slosh/pipeline/dag.hpp"

namespace slosh::pipeline::detail {

class DependencyScheduler {
 public:
  /// Starts at once: run(i) for every task, each only after run() returned for all its dependencies.
  DependencyScheduler(const TaskGraph& graph, int light_threads, std::function<void(std::size_t)> run);
  ~DependencyScheduler();
  DependencyScheduler(const DependencyScheduler&) = delete;
  DependencyScheduler& operator=(const DependencyScheduler&) = delete;
  bool finished();
  /// Waits for every task (and thread); rethrows the first exception a run() threw.
  void join();

 private:
  void ready(std::size_t i);  // with mu_ held
  void complete(std::size_t i);
  void light_loop();
  void run_one(std::size_t i);

  const TaskGraph& g_;
  std::function<void(std::size_t)> run_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::size_t> waiting_;  // unfinished dependencies per task
  std::vector<std::vector<std::size_t>> users_;
  std::deque<std::size_t> light_;
  std::size_t done_ = 0;
  std::vector<std::thread> pool_, heavy_;
  std::exception_ptr error_;
};

}  // namespace slosh::pipeline::detail
