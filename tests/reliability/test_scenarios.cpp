// The kill/resume and output-safety scenarios of docs/reliability.md: slosh simulate and slosh study
// interrupted by SIGINT, SIGTERM and SIGKILL, rerun with --force and --resume, with a damaged case, a
// failing case and a read-only output folder. Tiny 2D cases (1 m box, dx = 0.1 m) keep each to seconds.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "catalogue.hpp"
#include "run_slosh.hpp"
#include "slosh/common/io.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using namespace slosh::test;
using nlohmann::json;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// A 2D free decay of ~100 particles (0.5-1 s of wall time per simulated second on one core): 8 s runs long
/// enough to be interrupted after its first 0.2 s of probes.
std::string decay_args(const fs::path& out, double duration, const std::string& extra = "") {
  return "simulate --tank box:L=1,B=1,H=1 --fill 0.5 --dim 2 --dx 0.1 --motion none --initial-tilt 0.05 "
         "--threads 1 --quiet --duration " +
         std::to_string(duration) + " --out " + q(out) + " " + extra;
}

std::uintmax_t size_of(const fs::path& p) {
  std::error_code ec;
  const auto s = fs::file_size(p, ec);
  return ec ? 0 : s;
}

std::string text(const fs::path& p) { return slosh::read_text_file(p); }

/// Interrupts a simulate run with `sig` once it has written probes, then checks the interruption and that
/// --resume completes it to the same probes.csv as an uninterrupted run.
void interrupt_and_resume(int sig, const std::string& name) {
  TempDir d(name);
  const double duration = 8.0;
  REQUIRE(run_slosh(decay_args(d / "ref", duration), d / "ref.out", d / "ref.err") == 0);
  const pid_t pid = start_slosh(decay_args(d / "run", duration), d / "run.out", d / "run.err");
  REQUIRE(wait_until([&] { return size_of(d / "run/probes.csv") > 2000; }));
  ::kill(pid, sig);
  const int rc = wait_slosh(pid);
  INFO("stderr: ", text(d / "run.err"), "\nstdout: ", text(d / "run.out"));
  CHECK(rc == 130);
  CHECK(text(d / "run.out").find("status: interrupted") != std::string::npos);
  CHECK(text(d / "run.err").find("checkpoint written, continue with the same command plus --resume") !=
        std::string::npos);
  CHECK(fs::exists(d / "run/checkpoint.bin"));
  CHECK(json::parse(text(d / "run/run.json")).value("status", "") == "interrupted");
  // The same command again is refused (it would throw the interrupted run away); --resume completes it.
  CHECK(run_slosh(decay_args(d / "run", duration), d / "again.out", d / "again.err") == 2);
  CHECK(text(d / "again.err").find("already holds a run") != std::string::npos);
  REQUIRE(run_slosh(decay_args(d / "run", duration, "--resume"), d / "res.out", d / "res.err") == 0);
  CHECK(text(d / "run/probes.csv") == text(d / "ref/probes.csv"));
}

/// Runs the tiny study into `out`; the exit code.
int study(const fs::path& dir, const fs::path& out, const std::string& extra = "",
          const std::string& log = "study") {
  return run_slosh("study " + q(dir / "s.toml") + " --threads 1 --quiet --out " + q(out) + " " + extra,
                   dir / (log + ".out"), dir / (log + ".err"));
}

json manifest(const fs::path& out) { return json::parse(text(out / "manifest.json")); }

std::map<std::string, std::string> files_under(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = text(e.path());
  return m;
}

const std::string kCase = "rect-50-m";

}  // namespace

TEST_CASE(
    "scenario-simulate-sigint: SIGINT writes a checkpoint, exits 130, and --resume equals a whole run") {
  interrupt_and_resume(SIGINT, "sigint");
}

TEST_CASE("scenario-simulate-sigterm: SIGTERM does the same") { interrupt_and_resume(SIGTERM, "sigterm"); }

TEST_CASE(
    "scenario-simulate-sigint-relaxing: SIGINT while the initial packing relaxes stops it and writes "
    "nothing") {
  TempDir d("sigint-relaxing");
  fs::create_directories(d.path);
  // The study's box at dx 0.15 m on the accurate set (relaxed packing): its relaxation takes about 22 000
  // iterations, 1-2 min on 2 cores. The signal comes 0.5 s after the run's first line, once the handler
  // (installed a few statements after that line) is in place.
  const std::string args =
      "simulate --tank box:L=3,B=3,H=3 --fill 2 --dx 0.15 --formulation accurate --motion none --threads 1 "
      "--duration 1 --out " +
      q(d / "run");
  const pid_t pid = start_slosh(args, d / "run.out", d / "run.err");
  REQUIRE(wait_until([&] {
    return size_of(d / "run.err") > 0 &&
           text(d / "run.err").find("formulation accurate") != std::string::npos;
  }));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ::kill(pid, SIGINT);
  const int rc = wait_slosh(pid);
  const std::string err = text(d / "run.err");
  INFO("stderr: ", err);
  CHECK(rc == 130);
  CHECK(err.find("interrupted while relaxing the initial packing, before t = 0; nothing written") !=
        std::string::npos);
  for (const char* name : {"checkpoint.bin", "run.json", "probes.csv", "health.csv"})
    CHECK_MESSAGE(!fs::exists(d / "run" / name), name);
}

TEST_CASE(
    "scenario-simulate-kill9-resume: after kill -9, --resume from the last checkpoint equals a whole run") {
  TempDir d("kill9");
  const double duration = 8.0;
  const std::string often = "--checkpoint-minutes 0.002";  // every 0.12 s of wall time
  REQUIRE(run_slosh(decay_args(d / "ref", duration, often), d / "ref.out", d / "ref.err") == 0);
  const pid_t pid = start_slosh(decay_args(d / "run", duration, often), d / "run.out", d / "run.err");
  REQUIRE(wait_until(
      [&] { return fs::exists(d / "run/checkpoint.bin") && size_of(d / "run/probes.csv") > 4000; }));
  ::kill(pid, SIGKILL);
  CHECK(wait_slosh(pid) == 128 + SIGKILL);
  REQUIRE(run_slosh(decay_args(d / "run", duration, often + " --resume"), d / "res.out", d / "res.err") == 0);
  CHECK(text(d / "run/probes.csv") == text(d / "ref/probes.csv"));
}

TEST_CASE("scenario-simulate-force: --force replaces a finished run, leaving none of its files") {
  TempDir d("force");
  REQUIRE(run_slosh(decay_args(d / "run", 0.2, "--pressure-times 0.1"), d / "a.out", d / "a.err") == 0);
  REQUIRE(fs::exists(d / "run/pressure_t0.100.csv"));
  REQUIRE(run_slosh(decay_args(d / "run", 0.3), d / "b.out", d / "b.err") == 2);  // refused without --force
  REQUIRE(run_slosh(decay_args(d / "run", 0.3, "--force"), d / "b.out", d / "b.err") == 0);
  CHECK_FALSE(fs::exists(d / "run/pressure_t0.100.csv"));  // the old run's profile is gone
  CHECK(text(d / "b.out").find("t_end_s: 0.300000") != std::string::npos);
}

TEST_CASE(
    "scenario-study-force-scratch: study --force reruns an SPH case from t = 0, not from its checkpoint") {
  TempDir d("study-force");
  write(d / "s.toml", tiny_study(0.2, 20.0));
  REQUIRE(study(d.path, d / "out") == 0);
  REQUIRE(fs::exists(d / ("out/cases/" + kCase + "/checkpoint.bin")));
  REQUIRE(study(d.path, d / "out", "--force") == 0);
  const json t = manifest(d / "out")["tasks"]["sph/" + kCase];
  CHECK(t["status"] == "done");
  CHECK(t["outputs"]["resumed"] == false);
}

TEST_CASE("scenario-study-damaged-case: a truncated probes.csv makes the case rerun from scratch, once") {
  TempDir d("study-damaged");
  write(d / "s.toml", tiny_study(0.2, 20.0));
  REQUIRE(study(d.path, d / "out") == 0);
  const fs::path probes = d / ("out/cases/" + kCase + "/probes.csv");
  const std::string good = text(probes);
  fs::resize_file(probes, good.size() / 2);
  const int rc = study(d.path, d / "out", "", "second");
  INFO("stderr: ", text(d / "second.err"));
  CHECK(rc == 0);
  CHECK(text(d / "second.err").find("starting the case again from t = 0") != std::string::npos);
  CHECK(text(probes) == good);  // the rerun reproduces the undamaged file
  CHECK(study(d.path, d / "out", "", "third") == 0);
  CHECK(manifest(d / "out")["tasks"]["sph/" + kCase]["status"] == "reused");
}

TEST_CASE("scenario-study-failure-keeps-good: a failing run keeps the last good tables and report") {
  TempDir d("study-keep");
  write(d / "s.toml", tiny_study(0.2, 20.0));
  REQUIRE(study(d.path, d / "out") == 0);
  const auto tables = files_under(d / "out/tables");
  const std::string report = text(d / "out/report.html");
  REQUIRE(!tables.empty());
  // The next run's case cannot write its probes (a folder stands in the file's place): it fails.
  const fs::path probes = d / ("out/cases/" + kCase + "/probes.csv");
  fs::remove(probes);
  fs::create_directories(probes);
  const int rc = study(d.path, d / "out", "--set solver.cfl=0.19", "failing");
  const std::string err = text(d / "failing.err");
  INFO("stderr: ", err);
  CHECK(rc == 1);
  for (const auto& [rel, content] : tables) CHECK_MESSAGE(text(d / "out/tables" / rel) == content, rel);
  CHECK(text(d / "out/report.html") == report);
  CHECK(fs::exists(d / "out/report.partial.html"));
  CHECK(err.find("report.partial.html (incomplete; the last complete one") != std::string::npos);
  // Repaired, the next run writes complete tables and report in place again.
  fs::remove(probes);
  REQUIRE(study(d.path, d / "out", "--set solver.cfl=0.19", "repaired") == 0);
  CHECK(manifest(d / "out")["tasks"]["report"]["outputs"].value("degraded", false) == false);
}

TEST_CASE(
    "scenario-study-sigint-report: an interrupted study exits 130 and names no report it did not write") {
  TempDir d("study-sigint");
  write(d / "s.toml", tiny_study(300.0, 400.0));
  const pid_t pid = start_slosh("study " + q(d / "s.toml") + " --threads 1 --quiet --out " + q(d / "out"),
                                d / "s.out", d / "s.err");
  REQUIRE(wait_until([&] { return size_of(d / ("out/cases/" + kCase + "/probes.csv")) > 1000; }));
  ::kill(pid, SIGINT);
  const int rc = wait_slosh(pid);
  const std::string err = text(d / "s.err");
  INFO("stderr: ", err);
  CHECK(rc == 130);
  CHECK(err.find("report:") == std::string::npos);
  CHECK_FALSE(fs::exists(d / "out/report.html"));
  CHECK(manifest(d / "out")["tasks"]["sph/" + kCase]["status"] == "cancelled");
}

TEST_CASE(
    "scenario-study-readonly-quiet: a finished study whose folder cannot be written warns once under -q") {
  TempDir d("study-readonly");
  write(d / "s.toml", tiny_study(0.2, 20.0));
  REQUIRE(study(d.path, d / "out") == 0);
  if (::geteuid() == 0) {
    // root writes through permission bits: make every manifest write fail by a folder in its place.
    fs::remove(d / "out/manifest.json");
    fs::create_directories(d / "out/manifest.json");
  } else {
    for (const auto& e : fs::recursive_directory_iterator(d / "out"))
      fs::permissions(e.path(), fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write,
                      fs::perm_options::remove);
    fs::permissions(d / "out", fs::perms::owner_write, fs::perm_options::remove);
  }
  const int rc = study(d.path, d / "out", "", "readonly");
  const std::string err = text(d / "readonly.err");
  INFO("stderr: ", err);
  CHECK(rc == 0);
  std::size_t warnings = 0;
  for (auto at = err.find("WARNING"); at != std::string::npos; at = err.find("WARNING", at + 1)) ++warnings;
  CHECK(warnings == 1);
  fs::permissions(d / "out", fs::perms::owner_all, fs::perm_options::add);
  for (const auto& e : fs::recursive_directory_iterator(d / "out"))
    fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
}
