// The task runner's output safety (docs/reliability.md): a table whose input failed never replaces the last
// good one, --force reaches the task, and a manifest that cannot be written warns once.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <doctest/doctest.h>

#include "slosh/common/io.hpp"
#include "slosh/pipeline/dag.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using namespace slosh::pipeline;

namespace {

/// "case" succeeds or throws; "table" (runs_after_failure) writes what it saw.
TaskGraph graph(bool case_fails, int version) {
  TaskGraph g;
  g.add({.id = "case", .kind = "dummy", .inputs = {{"v", version}}, .run = [case_fails](Context& c) {
           if (case_fails) throw std::runtime_error("diverged");
           c.write_text("case.txt", "ok\n");
           return json{{"files", {"case.txt"}}};
         }});
  g.add({.id = "table", .kind = "dummy", .deps = {"case"}, .runs_after_failure = true, .run = [](Context& c) {
           c.write_text("tables/t.md", "case " + to_string(c.dep_status("case")) + "\n");
           return json{{"files", {"tables/t.md"}}, {"force", c.force()}};
         }});
  g.add(
      {.id = "report", .kind = "dummy", .deps = {"table"}, .runs_after_failure = true, .run = [](Context& c) {
         const std::string t =
             slosh::read_text_file(c.out_dir() / c.upstream("table")["files"][0].get<std::string>());
         c.write_text("report.html", t);
         return json{{"files", {"report.html"}}};
       }});
  return g;
}

struct Warnings final : ProgressSink {
  int n = 0;
  void warning(const std::string&, const std::string&) override { ++n; }
};

RunSummary run(const TaskGraph& g, const fs::path& out, bool force = false, ProgressSink* sink = nullptr) {
  LocalExecutor ex({.threads = 1});
  RunOptions o;
  o.out_dir = out;
  o.force = force;
  o.progress = sink;
  return run_graph(g, ex, o);
}

}  // namespace

TEST_CASE("dag: a degraded run writes beside the last good outputs, the next good run writes in place") {
  slosh::test::TempDir d("dag-degraded");
  REQUIRE(run(graph(false, 1), d.path).ok());
  CHECK(slosh::read_text_file(d / "tables/t.md") == "case done\n");
  const auto bad = run(graph(true, 2), d.path);
  CHECK(bad.at("table").status == TaskStatus::Done);
  CHECK(bad.at("table").outputs["degraded"] == true);
  CHECK(bad.at("table").outputs["files"][0] == "tables/t.partial.md");
  CHECK(bad.at("report").outputs["beside"] == true);  // degraded through its dependency, not a failure
  CHECK(slosh::read_text_file(d / "tables/t.md") == "case done\n");  // kept
  CHECK(slosh::read_text_file(d / "tables/t.partial.md") == "case failed\n");
  CHECK(slosh::read_text_file(d / "report.html") == "case done\n");
  CHECK(slosh::read_text_file(d / "report.partial.html") == "case failed\n");
  REQUIRE(run(graph(false, 3), d.path).ok());
  CHECK(slosh::read_text_file(d / "report.html") == "case done\n");
}

TEST_CASE("dag: with no good outputs yet, a degraded run writes in place, marked degraded") {
  slosh::test::TempDir d("dag-degraded-first");
  const auto bad = run(graph(true, 1), d.path);
  CHECK(bad.at("table").outputs["files"][0] == "tables/t.md");
  CHECK(bad.at("table").outputs["degraded"] == true);
  // The next degraded run may replace it (it is no better), and still does not write beside.
  const auto again = run(graph(true, 2), d.path);
  CHECK(again.at("table").outputs["files"][0] == "tables/t.md");
}

TEST_CASE("dag: --force reaches the task, a manifest that cannot be written warns once") {
  slosh::test::TempDir d("dag-force");
  REQUIRE(run(graph(false, 1), d.path).ok());
  CHECK(run(graph(false, 1), d.path, true).at("table").outputs["force"] == true);
  fs::remove(d / "manifest.json");
  fs::create_directories(d / "manifest.json");  // every write of the manifest now fails
  Warnings w;
  CHECK(run(graph(false, 1), d.path, false, &w).ok());
  CHECK(w.n == 1);
}
