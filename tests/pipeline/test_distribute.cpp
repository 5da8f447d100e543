// Internals of the study beyond one process: the dependency scheduler of the MpiExecutor, the ETA over all
// heavy work and the ranks' line on the terminal, --shard parsing.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include <doctest/doctest.h>

#include "distribute.hpp"
#include "progress.hpp"
#include "scheduler.hpp"
#include "slosh/common/error.hpp"

using namespace slosh::pipeline;

namespace {

Task task(const std::string& id, std::vector<std::string> deps, bool heavy,
          std::function<json(Context&)> run) {
  Task t;
  t.id = id;
  t.kind = "dummy";
  t.deps = std::move(deps);
  t.heavy = heavy;
  t.run = std::move(run);
  return t;
}

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) s.append(buf, n);
  return s;
}

}  // namespace

TEST_CASE("scheduler: heavy tasks each get a thread of their own, light ones follow their dependencies") {
  // Two heavy tasks that each wait (bounded) for the other to start: only possible if neither holds the
  // single light thread. The light task after them must run last.
  TaskGraph g;
  for (const char* id : {"h1", "h2"}) g.add(task(id, {}, true, [](Context&) { return json::object(); }));
  g.add(task("light", {"h1", "h2"}, false, [](Context&) { return json::object(); }));
  std::atomic<int> started{0};
  std::mutex mu;
  std::vector<std::string> order;
  int saw_other = 0;
  detail::DependencyScheduler sched(g, 1, [&](std::size_t i) {
    const std::string id = g.task(i).id;
    if (g.task(i).heavy) {
      ++started;
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (started.load() < 2 && std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::lock_guard lk(mu);
      saw_other += started.load() == 2;
    }
    std::lock_guard lk(mu);
    order.push_back(id);
  });
  sched.join();
  CHECK(sched.finished());
  CHECK(saw_other == 2);
  REQUIRE(order.size() == 3);
  CHECK(order.back() == "light");
}

TEST_CASE("scheduler: an exception from a run comes back from join, the other tasks still run") {
  TaskGraph g;
  g.add(task("a", {}, false, [](Context&) { return json::object(); }));
  g.add(task("b", {}, true, [](Context&) { return json::object(); }));
  std::atomic<int> ran{0};
  detail::DependencyScheduler sched(g, 2, [&](std::size_t i) {
    ++ran;
    if (g.task(i).id == "b") throw std::runtime_error("disk full");
  });
  CHECK_THROWS_WITH(sched.join(), "disk full");
  CHECK(ran.load() == 2);
}

TEST_CASE("progress: the ETA over all heavy work is the longest-first schedule of what is left") {
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  {
    detail::TerminalProgress p(false, 0.0, f);
    // Work a = 1, b = 1, c = 2 units at 10 s per unit, 2 ranks. Nothing measured yet (1 % done): a runs,
    // 10 s left; c (20 s) goes to the idle rank, b (10 s) after a: all done after 20 s.
    p.set_plan({{"a", 1.0}, {"b", 1.0}, {"c", 2.0}}, 2, 10.0);
    p.set_remote(true, 0.0);
    for (const char* id : {"a", "b", "c"}) p.task_started(id, "sph");  // queued for a rank
    p.task_placed("a", {{"rank", 1}, {"host", "node7"}, {"pid", 42}, {"threads", 8}});
    p.task_progress("a", 0.01, 1.0, "s");
  }
  const std::string out = read_all(f);
  std::fclose(f);
  INFO(out);
  CHECK(out.find("start   a                            on rank 1 @ node7 (pid 42, 8 threads)") !=
        std::string::npos);
  CHECK(out.find("0/3 heavy tasks finished, 1 running: a 1 % (rank 1); ETA of all heavy work 20s") !=
        std::string::npos);
}

TEST_CASE("--shard K/N: K counts from 0, anything else is an input error naming --shard") {
  CHECK(detail::parse_shard("0/1").k == 0);
  CHECK(detail::parse_shard("3/16").n == 16);
  CHECK(detail::parse_shard("15/16").label() == "15/16");
  for (const char* bad : {"16/16", "", "3", "/4", "1/", "-1/4", "1/0", "x/2", "1/2/3", "1.5/3"})
    CHECK_THROWS_WITH_AS(detail::parse_shard(bad), doctest::Contains("--shard"), slosh::InputError);
  CHECK(detail::shard_manifest({2, 5}) == "manifest-shard-2-of-5.json");
}
