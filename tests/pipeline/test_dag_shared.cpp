// The task runner on an OUT shared by several processes: claims (two processes never run one task at once,
// a killed holder's claim is released), tasks run elsewhere (Executor::run_elsewhere + run_call), cost
// shares for job arrays, graph fingerprints.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <doctest/doctest.h>

#include "slosh/common/io.hpp"
#include "slosh/pipeline/dag.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using namespace slosh::pipeline;

namespace {

fs::path fresh_dir(const std::string& name) { return slosh::test::fresh_dir("dagsh-" + name); }

/// Appends "<id> <pid>" to OUT/ran.log each time it runs (O_APPEND lines are atomic), after `sleep_ms`.
Task logged(const std::string& id, std::vector<std::string> deps, int sleep_ms, bool heavy = false) {
  Task t;
  t.id = id;
  t.kind = "dummy";
  t.deps = std::move(deps);
  t.heavy = heavy;
  t.inputs = {{"id", id}};
  t.run = [id, sleep_ms](Context& c) {
    std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms));
    std::ofstream(c.out_dir() / "ran.log", std::ios::app) << id << " " << ::getpid() << "\n";
    c.write_text(id + ".txt", id + "\n");
    return json{{"files", {id + ".txt"}}, {"value", id}};
  };
  return t;
}

TaskGraph two_step(int sleep_ms) {
  TaskGraph g;
  g.add(logged("a", {}, sleep_ms));
  g.add(logged("b", {"a"}, sleep_ms));
  return g;
}

RunSummary run_local(const TaskGraph& g, const fs::path& out, const std::string& manifest = "manifest.json") {
  LocalExecutor ex({.threads = 2});
  RunOptions o;
  o.out_dir = out;
  o.manifest_name = manifest;
  o.claim_poll_s = 0.05;
  return run_graph(g, ex, o);
}

std::size_t count_lines(const fs::path& p, const std::string& prefix) {
  std::size_t n = 0;
  for (const auto& l : slosh::read_lines(p)) n += l.rfind(prefix, 0) == 0;
  return n;
}

/// Runs the body of every heavy task through run_call() on a graph of its own (as another process would),
/// recording where it "ran"; light tasks run here.
class OtherProcessExecutor final : public Executor {
 public:
  OtherProcessExecutor(TaskGraph twin, fs::path out) : twin_(std::move(twin)), out_(std::move(out)) {}
  void execute(const TaskGraph& g, const std::function<void(std::size_t, int)>& attempt) override {
    LocalExecutor({.threads = 2}).execute(g, attempt);
  }
  std::optional<json> run_elsewhere(const TaskGraph& g, const TaskCall& call) override {
    if (!g.task(call.id).heavy) return std::nullopt;
    ++calls;
    RunOptions o;
    o.out_dir = out_;
    o.ran_on = {{"rank", 7}};
    // Through JSON both ways, as the MPI messages carry it.
    return json::parse(run_call(twin_, TaskCall::from_json(json::parse(call.to_json().dump())), o).dump());
  }
  int calls = 0;

 private:
  TaskGraph twin_;
  fs::path out_;
};

}  // namespace

TEST_CASE("claims: two processes running one graph on one OUT at once run each task once") {
  const auto out = fresh_dir("twice");
  std::vector<pid_t> kids;
  for (int k = 0; k < 2; ++k) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      // Task "a" takes 1.5 s, so the second process finds it claimed; each writes its own manifest.
      const auto s = run_local(two_step(1500), out, fmt::format("manifest-{}.json", k));
      std::_Exit(s.ok() ? 10 + static_cast<int>(s.count(TaskStatus::Reused)) : 1);
    }
    kids.push_back(pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::vector<int> codes;
  for (pid_t p : kids) {
    int status = 0;
    ::waitpid(p, &status, 0);
    REQUIRE(WIFEXITED(status));
    codes.push_back(WEXITSTATUS(status));
  }
  // One process ran both tasks (0 reused), the other waited for each claim and reused both (2 reused).
  std::sort(codes.begin(), codes.end());
  CHECK(codes == std::vector<int>{10, 12});
  CHECK(count_lines(out / "ran.log", "a ") == 1);
  CHECK(count_lines(out / "ran.log", "b ") == 1);
  // And a third run reuses both from the stamps.
  const auto s = run_local(two_step(0), out);
  CHECK(s.count(TaskStatus::Reused) == 2);
  fs::remove_all(out);
}

TEST_CASE("claims: the claim of a process killed mid-task is released, and the task reruns") {
  const auto out = fresh_dir("killed");
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    run_local(two_step(60000), out);  // killed while "a" sleeps
    std::_Exit(0);
  }
  // Wait until the child holds the claim on "a" (its lock file names it), then kill -9.
  const fs::path lock = out / ".tasks" / "a.lock";
  for (int i = 0; i < 400 && !(fs::exists(lock) && fs::file_size(lock) > 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(fs::exists(lock));
  CHECK(slosh::read_text_file(lock).find(fmt::format("\"pid\":{}", pid)) != std::string::npos);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  CHECK(WIFSIGNALED(status));
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = run_local(two_step(0), out);
  CHECK(s.ok());
  CHECK(s.at("a").status == TaskStatus::Done);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 30);
  fs::remove_all(out);
}

TEST_CASE("run_elsewhere: a heavy task run by another process is recorded with where it ran") {
  const auto out = fresh_dir("elsewhere");
  auto build = [] {
    TaskGraph g;
    g.add(logged("motion", {}, 0));
    g.add(logged("sph", {"motion"}, 0, true));
    Task table;
    table.id = "table";
    table.kind = "dummy";
    table.deps = {"sph"};
    table.run = [](Context& c) { return json{{"saw", c.upstream("sph")["value"]}}; };
    g.add(table);
    return g;
  };
  const TaskGraph g = build();
  OtherProcessExecutor ex(build(), out);
  RunOptions o;
  o.out_dir = out;
  auto s = run_graph(g, ex, o);
  CHECK(s.ok());
  CHECK(ex.calls == 1);
  CHECK(s.at("sph").status == TaskStatus::Done);
  CHECK(s.at("table").outputs["saw"] == "sph");
  const json m = json::parse(slosh::read_text_file(out / "manifest.json"));
  CHECK(m["tasks"]["sph"]["ran_on"]["rank"] == 7);
  CHECK(m["tasks"]["sph"]["ran_on"]["pid"] == ::getpid());
  CHECK_FALSE(m["tasks"]["motion"]["ran_on"].contains("rank"));
  // The other process wrote the stamp: a plain local run reuses everything.
  s = run_local(g, out);
  CHECK(s.count(TaskStatus::Reused) == 3);
  fs::remove_all(out);
}

TEST_CASE("run_elsewhere: a task lost elsewhere fails, its dependants are skipped, the rest runs") {
  const auto out = fresh_dir("lost");
  class Losing final : public Executor {
   public:
    void execute(const TaskGraph& g, const std::function<void(std::size_t, int)>& attempt) override {
      LocalExecutor({.threads = 1}).execute(g, attempt);
    }
    std::optional<json> run_elsewhere(const TaskGraph& g, const TaskCall& call) override {
      if (!g.task(call.id).heavy) return std::nullopt;
      return json{{"status", "failed"}, {"error", "rank 3 was lost"}, {"ran_on", {{"rank", 3}}}};
    }
  } ex;
  TaskGraph g;
  g.add(logged("sph", {}, 0, true));
  g.add(logged("compare", {"sph"}, 0));
  g.add(logged("other", {}, 0));
  RunOptions o;
  o.out_dir = out;
  const auto s = run_graph(g, ex, o);
  CHECK(s.at("sph").status == TaskStatus::Failed);
  CHECK(s.at("sph").error == "rank 3 was lost");
  CHECK(s.at("compare").status == TaskStatus::Skipped);
  CHECK(s.at("other").status == TaskStatus::Done);
  CHECK_FALSE(fs::exists(out / ".tasks" / "sph.json"));  // failed: no stamp, the next run retries it
  fs::remove_all(out);
}

TEST_CASE("run_elsewhere: a degraded heavy task runs here, never elsewhere, and writes no stamp") {
  // Only this process knows that the task writes beside intact good outputs (dag.hpp "Degraded runs").
  const auto out = fresh_dir("degraded-here");
  auto build = [](bool fail) {
    TaskGraph g;
    Task motion;
    motion.id = "motion";
    motion.kind = "dummy";
    motion.inputs = {{"fail", fail}};
    motion.run = [fail](Context&) -> json {
      if (fail) throw std::runtime_error("record unreadable");
      return json{{"value", "motion"}};
    };
    g.add(motion);
    Task sph = logged("sph", {"motion"}, 0, true);
    sph.runs_after_failure = true;
    g.add(sph);
    return g;
  };
  OtherProcessExecutor ex(build(false), out);
  RunOptions o;
  o.out_dir = out;
  auto s = run_graph(build(false), ex, o);  // good: the heavy task goes elsewhere
  REQUIRE(s.ok());
  CHECK(ex.calls == 1);
  OtherProcessExecutor ex2(build(true), out);
  s = run_graph(build(true), ex2, o);
  CHECK(s.at("motion").status == TaskStatus::Failed);
  CHECK(s.at("sph").status == TaskStatus::Done);
  CHECK(s.at("sph").outputs.value("degraded", false));
  CHECK(s.at("sph").outputs.value("beside", false));  // beside the good sph.txt of the first run
  CHECK(ex2.calls == 0);
  // The stamp is still the good run's (a degraded run writes none).
  const json stamp = json::parse(slosh::read_text_file(out / ".tasks" / "sph.json"));
  CHECK_FALSE(stamp["outputs"].value("degraded", false));
  fs::remove_all(out);
}

TEST_CASE("balance_shares: longest first to the least loaded share, deterministic") {
  // By hand: loads after each step a5 -> [5,0], b4 -> [5,4], c3 -> [5,7], d3 -> [8,7], e3 -> [8,10].
  const WorkEstimate w = {{"e", 3}, {"d", 3}, {"c", 3}, {"b", 4}, {"a", 5}};
  const auto two = balance_shares(w, 2);
  CHECK(two == std::vector<std::vector<std::string>>{{"a", "d"}, {"b", "c", "e"}});
  CHECK(balance_shares(w, 1) == std::vector<std::vector<std::string>>{{"a", "b", "c", "d", "e"}});
  const auto seven = balance_shares(w, 7);  // more shares than tasks: the last two are empty
  CHECK(seven.size() == 7);
  CHECK(seven[5].empty());
  CHECK(seven[6].empty());
  CHECK_THROWS_AS(balance_shares(w, 0), std::invalid_argument);
}

TEST_CASE("graph: select_ids keeps the tasks and their upstream, and fingerprints tell graphs apart") {
  auto build = [](int sleep) {
    TaskGraph g;
    g.add(logged("m1", {}, sleep));
    g.add(logged("m2", {}, 0));
    g.add(logged("s1", {"m1"}, 0, true));
    g.add(logged("s2", {"m2"}, 0, true));
    return g;
  };
  const TaskGraph g = build(0);
  const TaskGraph s = g.select_ids({"s1"});
  CHECK(s.size() == 2);
  CHECK(s.contains("m1"));
  CHECK_FALSE(s.contains("s2"));
  CHECK_THROWS_AS(g.select_ids({"nope"}), std::invalid_argument);
  CHECK(g.fingerprint() == build(5).fingerprint());  // the run function is not part of it
  CHECK(g.fingerprint() != s.fingerprint());
  TaskGraph changed = build(0).select_ids({"s1", "s2"});
  CHECK(changed.fingerprint() == g.fingerprint());
  Task t = logged("m3", {}, 0);
  changed.add(t);
  CHECK(changed.fingerprint() != g.fingerprint());
}
