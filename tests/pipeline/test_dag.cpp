// The task runner on tiny graphs of dummy tasks: order, concurrency, failure isolation, reuse, resume.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <doctest/doctest.h>

#include "slosh/common/io.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/pipeline/dag.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using namespace slosh::pipeline;

namespace {

fs::path fresh_dir(const std::string& name) { return slosh::test::fresh_dir("dag-" + name); }

// Records the order in which tasks ran and how many times each ran.
struct Log {
  std::mutex mu;
  std::vector<std::string> order;
  void add(const std::string& s) {
    std::lock_guard lk(mu);
    order.push_back(s);
  }
  std::size_t pos(const std::string& s) {
    for (std::size_t i = 0; i < order.size(); ++i)
      if (order[i] == s) return i;
    return order.size();
  }
};

Task writer(const std::string& id, std::vector<std::string> deps, Log& log, int value = 1) {
  Task t;
  t.id = id;
  t.kind = "dummy";
  t.deps = std::move(deps);
  t.inputs = {{"value", value}};
  t.run = [&log, id](Context& c) {
    log.add(id);
    c.write_text(id + ".txt", id + "\n");
    return json{{"files", {id + ".txt"}}, {"value", c.inputs().at("value")}};
  };
  return t;
}

RunSummary run(const TaskGraph& g, const fs::path& out, int threads = 2, bool force = false,
               std::atomic<bool>* cancel = nullptr) {
  LocalExecutor ex({.threads = threads});
  RunOptions o;
  o.out_dir = out;
  o.force = force;
  o.cancel = cancel;
  return run_graph(g, ex, o);
}

}  // namespace

TEST_CASE("fnv1a64 and canonical JSON are stable") {
  // Published FNV-1a 64 test vectors (Fowler/Noll/Vo reference, "" and "a").
  CHECK(fnv1a64_hex("") == "cbf29ce484222325");
  CHECK(fnv1a64_hex("a") == "af63dc4c8601ec8c");
  CHECK(fnv1a64_hex("foobar") == "85944171f73967e8");
  // A file's hash, read in blocks, is that of its bytes: across a 64 KiB block boundary too.
  const slosh::test::TempDir dir("fnv");
  slosh::write_text_atomic(dir / "a", "foobar");
  CHECK(file_fnv1a64_hex(dir / "a") == std::optional<std::string>("85944171f73967e8"));
  const std::string big(70000, 'x');
  slosh::write_text_atomic(dir / "big", big);
  CHECK(file_fnv1a64_hex(dir / "big") == std::optional<std::string>(fnv1a64_hex(big)));
  CHECK(file_fnv1a64_hex(dir / "missing") == std::nullopt);
  CHECK(file_fnv1a64_hex(dir.path) == std::nullopt);  // a folder is no file
  // Key order does not change the canonical text (and thus the hash).
  json a = {{"b", 1}, {"a", {{"y", 2.5}, {"x", "s"}}}};
  json b = json::parse(R"({"a":{"x":"s","y":2.5},"b":1})");
  CHECK(canonical(a) == canonical(b));
  CHECK(canonical(a) == R"({"a":{"x":"s","y":2.5},"b":1})");
}

TEST_CASE("graph: duplicate ids, unknown deps and cycles are rejected") {
  Log log;
  TaskGraph g;
  g.add(writer("a", {}, log));
  CHECK_THROWS_AS(g.add(writer("a", {}, log)), std::invalid_argument);
  g.add(writer("b", {"nope"}, log));
  CHECK_THROWS_AS(g.topological_order(), std::invalid_argument);
  TaskGraph c;
  c.add(writer("x", {"y"}, log));
  c.add(writer("y", {"x"}, log));
  CHECK_THROWS_WITH_AS(c.topological_order(), doctest::Contains("cycle"), std::invalid_argument);
}

TEST_CASE("dag: dependencies run first and outputs flow downstream") {
  const auto out = fresh_dir("order");
  Log log;
  TaskGraph g;
  g.add(writer("c", {"b"}, log));
  g.add(writer("a", {}, log));
  g.add(writer("b", {"a"}, log));
  Task sum;
  sum.id = "sum";
  sum.kind = "dummy";
  sum.deps = {"a", "b", "c"};
  sum.run = [](Context& c) {
    return json{{"total", c.upstream("a")["value"].get<int>() + c.upstream("b")["value"].get<int>() +
                              c.upstream("c")["value"].get<int>()}};
  };
  g.add(sum);
  const auto s = run(g, out);
  CHECK(s.ok());
  REQUIRE(log.order.size() == 3);
  CHECK(log.pos("a") < log.pos("b"));
  CHECK(log.pos("b") < log.pos("c"));
  CHECK(s.at("sum").outputs["total"] == 3);
  // The manifest lists every task with its hash, times and status.
  const json m = json::parse(slosh::read_text_file(out / "manifest.json"));
  for (const char* id : {"a", "b", "c", "sum"}) {
    CHECK(m["tasks"][id]["status"] == "done");
    CHECK(m["tasks"][id]["input_hash"].get<std::string>().size() == 16);
    CHECK(!m["tasks"][id]["start"].get<std::string>().empty());
  }
  fs::remove_all(out);
}

TEST_CASE("dag: two independent tasks overlap in time") {
  const auto out = fresh_dir("overlap");
  std::atomic<int> started{0};
  std::atomic<int> saw_other{0};
  TaskGraph g;
  for (const char* id : {"p", "q"}) {
    Task t;
    t.id = id;
    t.kind = "dummy";
    t.run = [&](Context&) {
      ++started;
      // Wait (bounded) until the other task has started too: only possible if they run concurrently.
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (started.load() < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      if (started.load() == 2) ++saw_other;
      return json::object();
    };
    g.add(t);
  }
  const auto s = run(g, out, 2);
  CHECK(s.ok());
  CHECK(saw_other.load() == 2);
  fs::remove_all(out);
}

TEST_CASE("dag: heavy tasks share limited slots and get the thread budget") {
  const auto out = fresh_dir("heavy");
  std::atomic<int> running{0}, max_running{0}, threads_seen{0};
  TaskGraph g;
  for (int k = 0; k < 3; ++k) {
    Task t;
    t.id = fmt::format("sph{}", k);
    t.kind = "heavy";
    t.heavy = true;
    t.run = [&](Context& c) {
      const int now = ++running;
      int m = max_running.load();
      while (now > m && !max_running.compare_exchange_weak(m, now)) {
      }
      threads_seen = c.threads();
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      --running;
      return json::object();
    };
    g.add(t);
  }
  LocalExecutor ex({.threads = 2, .heavy_slots = 1, .heavy_threads = 2});
  RunOptions o;
  o.out_dir = out;
  const auto s = run_graph(g, ex, o);
  CHECK(s.ok());
  CHECK(max_running.load() == 1);
  CHECK(threads_seen.load() == 2);
  fs::remove_all(out);
}

TEST_CASE("dag: a task's own arena of two threads really runs on two threads") {
  // P (100 ms) and Q (10 ms) start side by side, one on the thread that waits for the graph and one on a
  // worker; C follows Q on Q's thread and opens an arena of 2 (a light task calling with_threads, as a
  // whole-budget simulation of slosh verify does; or a heavy task of heavy_threads 2), then counts the
  // distinct threads that ran its blocks. When Q ran on the worker, the waiting thread cannot
  // join C's arena: before the executor kept a worker free for nested arenas, C then ran on one thread
  // (about half of the repetitions).
  for (int rep = 0; rep < 8; ++rep) {
    const auto out = fresh_dir("nested-" + std::to_string(rep));
    std::mutex mu;
    std::condition_variable cv;
    std::set<std::thread::id> seen;
    // Two blocks that wait (up to 3 s) until two threads have arrived: a second thread that exists joins
    // however slowly the machine schedules it (CI runs other tests beside this one); with one thread the
    // first block times out and the second finds the same thread.
    auto blocks = [&] {
      slosh::parallel_for(2, 1, [&](std::size_t, std::size_t) {
        std::unique_lock lk(mu);
        seen.insert(std::this_thread::get_id());
        cv.notify_all();
        cv.wait_for(lk, std::chrono::seconds(3), [&] { return seen.size() >= 2; });
      });
    };
    auto sleeper = [](const char* id, int ms) {
      Task t;
      t.id = id, t.kind = "dummy";
      t.run = [ms](Context&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(ms));
        return json::object();
      };
      return t;
    };
    TaskGraph g;
    // Q first: the graph's roots are spawned in order and a worker steals the oldest, so Q (and after it
    // C) usually runs on the worker; P keeps the waiting thread busy meanwhile.
    g.add(sleeper("Q", 10));
    g.add(sleeper("P", 100));
    Task c;
    c.id = "C", c.kind = "dummy", c.deps = {"Q"}, c.heavy = rep % 2 == 1;
    c.run = [&, heavy = c.heavy](Context&) {
      if (heavy)
        blocks();
      else
        slosh::with_threads(2, blocks);
      return json::object();
    };
    g.add(c);
    LocalExecutor ex({.threads = 2, .heavy_slots = 1, .heavy_threads = 2});
    RunOptions o;
    o.out_dir = out;
    REQUIRE(run_graph(g, ex, o).ok());
    CAPTURE(rep);
    CHECK(seen.size() == 2);
    fs::remove_all(out);
  }
}

TEST_CASE("dag: a failure skips its dependants, not independent tasks") {
  const auto out = fresh_dir("fail");
  Log log;
  TaskGraph g;
  Task bad;
  bad.id = "bad";
  bad.kind = "dummy";
  bad.run = [](Context&) -> json { throw std::runtime_error("boom at t = 3 s"); };
  g.add(bad);
  g.add(writer("after_bad", {"bad"}, log));
  g.add(writer("independent", {}, log));
  Task table;
  table.id = "table";
  table.kind = "dummy";
  table.deps = {"bad", "independent"};
  table.runs_after_failure = true;
  table.run = [](Context& c) {
    return json{{"bad_status", to_string(c.dep_status("bad"))}, {"bad_error", c.dep_error("bad")}};
  };
  g.add(table);
  const auto s = run(g, out);
  CHECK_FALSE(s.ok());
  CHECK(s.at("bad").status == TaskStatus::Failed);
  CHECK(s.at("bad").error == "boom at t = 3 s");
  CHECK(s.at("after_bad").status == TaskStatus::Skipped);
  CHECK(s.at("after_bad").error.find("bad") != std::string::npos);
  CHECK(s.at("independent").status == TaskStatus::Done);
  CHECK(s.at("table").status == TaskStatus::Done);
  CHECK(s.at("table").outputs["bad_status"] == "failed");
  CHECK(s.at("table").outputs["bad_error"] == "boom at t = 3 s");
  fs::remove_all(out);
}

TEST_CASE("dag: a second run reuses finished tasks, a changed input reruns it and its dependants") {
  const auto out = fresh_dir("reuse");
  Log log1, log2, log3, log4;
  auto build = [](Log& log, int b_value) {
    TaskGraph g;
    g.add(writer("a", {}, log));
    g.add(writer("b", {"a"}, log, b_value));
    g.add(writer("c", {"b"}, log));
    g.add(writer("d", {}, log));
    return g;
  };
  CHECK(run(build(log1, 1), out).ok());
  CHECK(log1.order.size() == 4);
  const auto s2 = run(build(log2, 1), out);
  CHECK(s2.ok());
  CHECK(log2.order.empty());
  CHECK(s2.count(TaskStatus::Reused) == 4);
  CHECK(s2.at("c").outputs["value"] == 1);  // outputs come back from the stamp
  const auto s3 = run(build(log3, 2), out);
  CHECK(log3.order == std::vector<std::string>{"b", "c"});
  CHECK(s3.at("a").status == TaskStatus::Reused);
  // A deleted output file makes its task run again; force reruns everything.
  fs::remove(out / "d.txt");
  Log log5;
  run(build(log5, 2), out);
  CHECK(log5.order == std::vector<std::string>{"d"});
  run(build(log4, 2), out, 2, /*force=*/true);
  CHECK(log4.order.size() == 4);
  fs::remove_all(out);
}

TEST_CASE("dag: an interrupted run (cancel flag) resumes without redoing finished work") {
  const auto out = fresh_dir("cancel");
  std::atomic<bool> cancel{false};
  Log log1, log2;
  auto build = [&](Log& log, bool interrupt) {
    TaskGraph g;
    g.add(writer("a", {}, log));
    Task b = writer("b", {"a"}, log);
    if (interrupt)
      b.run = [&cancel](Context& c) -> json {
        cancel = true;  // like SIGINT arriving while b runs; b saves nothing and reports it
        if (c.cancelled()) throw CancelledError("interrupted at t = 1.5 s (checkpoint written)");
        return json::object();
      };
    g.add(b);
    g.add(writer("c", {"b"}, log));
    return g;
  };
  const auto s1 = run(build(log1, true), out, 1, false, &cancel);
  CHECK(s1.at("a").status == TaskStatus::Done);
  CHECK(s1.at("b").status == TaskStatus::Cancelled);
  CHECK(s1.at("c").status == TaskStatus::Cancelled);  // never started
  CHECK_FALSE(s1.ok());
  cancel = false;
  const auto s2 = run(build(log2, false), out, 1, false, &cancel);
  CHECK(s2.ok());
  CHECK(s2.at("a").status == TaskStatus::Reused);
  CHECK(log2.order == std::vector<std::string>{"b", "c"});
  fs::remove_all(out);
}

TEST_CASE("dag: a killed process (kill -9 equivalent) loses only the task in flight") {
  const auto out = fresh_dir("kill");
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    Log log;
    TaskGraph g;
    g.add(writer("a", {}, log));
    Task b = writer("b", {"a"}, log);
    b.run = [](Context&) -> json {
      std::_Exit(9);  // dies abruptly, like kill -9: no handlers, no manifest update
    };
    g.add(b);
    g.add(writer("c", {"b"}, log));
    run(g, out, 1);
    std::_Exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 9);
  Log log;
  TaskGraph g;
  g.add(writer("a", {}, log));
  g.add(writer("b", {"a"}, log));
  g.add(writer("c", {"b"}, log));
  const auto s = run(g, out, 1);
  CHECK(s.ok());
  CHECK(s.at("a").status == TaskStatus::Reused);
  CHECK(log.order == std::vector<std::string>{"b", "c"});
  fs::remove_all(out);
}

TEST_CASE("graph: select keeps matching tasks and their upstream") {
  Log log;
  TaskGraph g;
  g.add(writer("motion/kobe", {}, log));
  g.add(writer("motion/ston", {}, log));
  g.add(writer("sph/box-67-kobe", {"motion/kobe"}, log));
  g.add(writer("sph/box-67-ston", {"motion/ston"}, log));
  const auto s = g.select("sph/*kobe");
  CHECK(s.size() == 2);
  CHECK(s.contains("motion/kobe"));
  CHECK_FALSE(s.contains("motion/ston"));
  CHECK(g.select("ston").size() == 2);  // no wildcard: substring
}
