#pragma once
// The one helper through which numerical code uses oneTBB. Work is split into fixed blocks
// (independent of the thread count) so that any reduction done per block and combined in block
// order gives bitwise identical results for 1 and N threads.
#include <cstddef>
#include <functional>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace slosh {

/// Calls body(begin, end) over [0, n) in blocks of at most `grain` items, in parallel.
/// Each index is visited exactly once; block boundaries depend only on n and grain.
template <class Body>
void parallel_for(std::size_t n, std::size_t grain, Body&& body) {
  if (n == 0) return;
  if (grain == 0) grain = 1;
  const std::size_t nblocks = (n + grain - 1) / grain;
  if (nblocks == 1) {
    body(std::size_t{0}, n);
    return;
  }
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, nblocks, 1),
      [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t b = r.begin(); b != r.end(); ++b) {
          const std::size_t lo = b * grain;
          const std::size_t hi = lo + grain < n ? lo + grain : n;
          body(lo, hi);
        }
      },
      tbb::simple_partitioner());
}

/// Number of threads the current arena may use.
inline int max_threads() { return tbb::this_task_arena::max_concurrency(); }

/// Runs fn() with at most `threads` worker threads (0 = all). Not a global setting: other cases in
/// the same process keep their own arenas.
template <class Fn>
decltype(auto) with_threads(int threads, Fn&& fn) {
  if (threads <= 0) return fn();
  tbb::task_arena arena(threads);
  return arena.execute(std::forward<Fn>(fn));
}

}  // namespace slosh
