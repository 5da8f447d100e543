// `slosh study` beyond one process, as a user runs it, on this machine (loopback): under mpirun, as job-array
// shards, with a rank killed mid-case, with one shard started twice. Every run must give the tables of the
// plain local run of the same study (the fixture test `distributed_reference` writes them once per ctest
// run into SLOSH_TEST_REF: smoke/ for the smoke preset, three/ for tests/pipeline/data/three-cases.toml).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <thread>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "skip.hpp"
#include "slosh/common/io.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr bool kMpi = SLOSH_TEST_WITH_MPI != 0;
const fs::path kRef = SLOSH_TEST_REF;
const std::string kThree = std::string("'") + SLOSH_TEST_DATA + "/three-cases.toml' --preset tests";

fs::path fresh(const std::string& name) { return slosh::test::fresh_path("dist-" + name); }

std::string slosh_cmd(const std::string& args) { return std::string("'") + SLOSH_BIN + "' " + args; }

/// Exits 77 (ctest: skipped) in a build without the MPI executor.
void require_mpi() {
  if (!kMpi) slosh::test::skip_case("this build has no MPI executor (SLOSH_MPI off or no MPI found)");
}

/// mpirun as CI runs it (as root: Open MPI refuses without these two variables), under `timeout` so that
/// a hang fails the test instead of stalling CI (a guard, not a time assertion).
std::string mpirun(const std::string& flags) {
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return std::string("timeout 900 '") + SLOSH_TEST_MPIEXEC + "' --oversubscribe " + flags + " ";
}

/// Runs `cmd` through the shell with stdout and stderr into `log`; the exit status.
int sh(const std::string& cmd, const fs::path& log) {
  const int rc = std::system((cmd + " > '" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/// Every tables/*.csv of `out` equals the reference's, byte for byte.
void same_tables(const fs::path& out, const fs::path& ref) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(ref / "tables")) {
    if (e.path().extension() != ".csv") continue;
    ++n;
    const fs::path mine = out / "tables" / e.path().filename();
    INFO("table " << e.path().filename());
    REQUIRE(fs::exists(mine));
    CHECK(slosh::read_text_file(mine) == slosh::read_text_file(e.path()));
  }
  CHECK(n == 3);
}

json manifest(const fs::path& out, const std::string& name = "manifest.json") {
  return json::parse(slosh::read_text_file(out / name));
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("smoke study: two shards one after the other, then a plain run, give the local tables") {
  const fs::path out = fresh("shards"), log = out.string() + ".log";
  const std::string base = "study --preset smoke --quiet --threads 2 --out '" + out.string() + "'";
  for (const char* k : {"0/2", "1/2"}) {
    INFO("shard " << k);
    const int rc = sh(slosh_cmd(base + " --shard " + k), log);
    INFO(slosh::read_text_file(log));
    REQUIRE(rc == 0);
  }
  CHECK_FALSE(fs::exists(out / "tables"));  // shards run heavy tasks and their upstream only
  const json m0 = manifest(out, "manifest-shard-0-of-2.json"),
             m1 = manifest(out, "manifest-shard-1-of-2.json");
  std::size_t sph0 = 0, sph1 = 0;
  for (const auto& [id, t] : m0["tasks"].items()) sph0 += id.rfind("sph/", 0) == 0;
  for (const auto& [id, t] : m1["tasks"].items()) sph1 += id.rfind("sph/", 0) == 0;
  CHECK(sph0 + sph1 == 16);  // disjoint shares of the 16 cases
  CHECK(sph0 == 8);          // equal cost classes: 8 each
  const int rc = sh(slosh_cmd(base), log);
  INFO(slosh::read_text_file(log));
  REQUIRE(rc == 0);
  const json m = manifest(out);
  std::set<json> shards;  // json, not strings: GCC 12 warns (wrongly) of a null deref in value<string>
  for (const auto& [id, t] : m["tasks"].items()) {
    if (id.rfind("sph/", 0) != 0) continue;
    CHECK_MESSAGE(t["status"] == "reused", id);  // the merge ran no SPH case
    shards.insert(t.at("ran_on").value("shard", json()));
  }
  CHECK(shards == std::set<json>{"0/2", "1/2"});
  same_tables(out, kRef / "smoke");
  fs::remove_all(out);
  fs::remove(log);
}

TEST_CASE("smoke study under mpirun --oversubscribe -n 3 gives the local tables") {
  require_mpi();
  const fs::path out = fresh("mpi3"), log = out.string() + ".log";
  const int rc = sh(mpirun("-n 3") + slosh_cmd("study --preset smoke --out '" + out.string() + "'"), log);
  const std::string text = slosh::read_text_file(log);
  INFO(text);
  REQUIRE(rc == 0);
  // The terminal names the rank of each case; the manifest the rank and host of every task.
  CHECK(text.find("MPI, 3 ranks on 1 host") != std::string::npos);
  CHECK(std::regex_search(text, std::regex("start   sph/\\S+ +on rank 1 @ ")));
  CHECK(std::regex_search(text, std::regex("start   sph/\\S+ +on rank 2 @ ")));
  const json m = manifest(out);
  std::set<int> ranks;
  for (const auto& [id, t] : m["tasks"].items()) {
    CHECK(t["status"] == "done");
    CHECK(!t.at("ran_on").value("host", "").empty());
    const int r = t.at("ran_on").value("rank", -1);
    if (id.rfind("sph/", 0) == 0)
      ranks.insert(r);
    else
      CHECK_MESSAGE(r == 0, id);  // light tasks on rank 0
  }
  CHECK(ranks == std::set<int>{1, 2});
  same_tables(out, kRef / "smoke");
  fs::remove_all(out);
  fs::remove(log);
}

TEST_CASE("a rank killed mid-case: that case fails, the others finish, and the rerun resumes it") {
  require_mpi();
  const fs::path out = fresh("kill"), log = out.string() + ".log";
  const std::string cmd =
      mpirun("--enable-recovery -n 3") + slosh_cmd("study " + kThree + " --out '" + out.string() + "'");
  const pid_t run = ::fork();
  REQUIRE(run >= 0);
  if (run == 0) {
    ::execl("/bin/sh", "sh", "-c", (cmd + " > '" + log.string() + "' 2>&1").c_str(), nullptr);
    std::_Exit(127);
  }
  // The first case placed on a rank: once its first checkpoint is on disk, kill -9 that rank.
  const std::regex started("start   sph/(\\S+) +on rank (\\d+) @ \\S+ \\(pid (\\d+)");
  std::smatch hit;
  std::string victim;
  for (int i = 0; i < 3000 && victim.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::string text = fs::exists(log) ? slosh::read_text_file(log) : "";
    if (!std::regex_search(text, hit, started) || !fs::exists(out / "cases" / hit.str(1) / "checkpoint.bin"))
      continue;
    REQUIRE_MESSAGE(text.find("done    sph/" + hit.str(1)) == std::string::npos,
                    "case ended before the kill");
    victim = hit.str(1);
    ::kill(static_cast<pid_t>(std::stol(hit.str(3))), SIGKILL);
  }
  REQUIRE(!victim.empty());
  int status = 0;
  ::waitpid(run, &status, 0);
  INFO(slosh::read_text_file(log));
  json m = manifest(out);
  const json& lost = m["tasks"]["sph/" + victim];
  CHECK(lost["status"] == "failed");
  CHECK(lost["error"].get<std::string>().find("was lost while running it") != std::string::npos);
  for (const auto& [id, t] : m["tasks"].items())
    if (id != "sph/" + victim && id != "compare/" + victim) CHECK_MESSAGE(t["status"] == "done", id);
  CHECK(fs::exists(out / "tables" / "table3.csv"));  // the tables are written around the failed case
  // The same command again: the case resumes from its checkpoint, nothing else reruns.
  REQUIRE(sh(cmd, log) == 0);
  m = manifest(out);
  CHECK(m["tasks"]["sph/" + victim]["status"] == "done");
  CHECK(m["tasks"]["sph/" + victim]["outputs"]["resumed"] == true);
  for (const auto& [id, t] : m["tasks"].items())
    if (id.rfind("sph/", 0) == 0 && id != "sph/" + victim) CHECK(t["status"] == "reused");
  same_tables(out, kRef / "three");
  fs::remove_all(out);
  fs::remove(log);
}

TEST_CASE("one shard started twice at once runs each case once, and the merge gives the local tables") {
  const fs::path out = fresh("twice");
  const fs::path log[2] = {out.string() + ".0.log", out.string() + ".1.log"};
  const std::string cmd =
      slosh_cmd("study " + kThree + " --threads 1 --shard 0/1 --out '" + out.string() + "'");
  pid_t kids[2];
  for (int k = 0; k < 2; ++k) {
    kids[k] = ::fork();
    REQUIRE(kids[k] >= 0);
    if (kids[k] == 0) {
      ::execl("/bin/sh", "sh", "-c", (cmd + " > '" + log[k].string() + "' 2>&1").c_str(), nullptr);
      std::_Exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  std::string both;
  for (int k = 0; k < 2; ++k) {
    int status = 0;
    ::waitpid(kids[k], &status, 0);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    both += slosh::read_text_file(log[k]);
  }
  INFO(both);
  for (const char* c : {"rect-67-ston", "rect-67-banjaluka", "rect-67-third"}) {
    CHECK_MESSAGE(count(both, std::string("done    sph/") + c + " ") == 1, c);   // ran once
    CHECK_MESSAGE(count(both, std::string("reused  sph/") + c + "\n") == 1, c);  // the other waited
  }
  CHECK(both.find("claimed by {") != std::string::npos);
  const fs::path merge = out.string() + ".merge.log";
  REQUIRE(sh(slosh_cmd("study " + kThree + " --quiet --out '" + out.string() + "'"), merge) == 0);
  same_tables(out, kRef / "three");
  fs::remove_all(out);
  for (const auto& l : log) fs::remove(l);
  fs::remove(merge);
}

TEST_CASE("scripts/slurm-study.sh: an array of shards and a dependent merge give the local tables") {
  // A stand-in for sbatch: runs an array job's elements one after the other at once (SLURM_ARRAY_* set),
  // a dependent job only if every element before it succeeded (afterok), and prints a job id.
  const fs::path out = fresh("slurm"), bin = out.string() + ".bin", log = out.string() + ".log";
  fs::create_directories(bin);
  slosh::write_text_atomic(bin / "sbatch", R"(#!/bin/sh
state="$(dirname "$0")/state"; array=""; script=""
for a in "$@"; do case "$a" in --array=*) array="${a#--array=}" ;; -*) ;; *) script="$a" ;; esac; done
echo "sbatch $*" >> "$state.calls"
id=$(( $(cat "$state.id" 2>/dev/null || echo 100) + 1 )); echo $id > "$state.id"
if [ -n "$array" ]; then
  k=${array%-*}
  while [ $k -le ${array#*-} ]; do
    SLURM_ARRAY_JOB_ID=$id SLURM_ARRAY_TASK_ID=$k bash "$script" >> "$state.jobs" 2>&1 || touch "$state.failed"
    k=$((k + 1))
  done
elif [ ! -e "$state.failed" ]; then
  SLURM_JOB_ID=$id bash "$script" >> "$state.jobs" 2>&1 || touch "$state.failed"
fi
echo $id
)");
  fs::permissions(bin / "sbatch", fs::perms::owner_all);
  const std::string cmd = "PATH='" + bin.string() + "':\"$PATH\" bash '" + SLOSH_SOURCE_DIR +
                          "/scripts/slurm-study.sh' -n 2 -c 2 -s '" + SLOSH_BIN + "' -o '" + out.string() +
                          "' -- " + kThree + " --quiet";
  const int rc = sh(cmd, log);
  const std::string jobs = fs::exists(bin / "state.jobs") ? slosh::read_text_file(bin / "state.jobs") : "";
  INFO(slosh::read_text_file(log) << jobs);
  REQUIRE(rc == 0);
  CHECK_FALSE(fs::exists(bin / "state.failed"));
  const std::string calls = slosh::read_text_file(bin / "state.calls");
  CHECK(calls.find("--array=0-1") != std::string::npos);
  CHECK(calls.find("--dependency=afterok:101") != std::string::npos);
  const json m = manifest(out);
  std::set<json> elements;
  for (const auto& [id, t] : m["tasks"].items())
    if (id.rfind("sph/", 0) == 0) {
      CHECK(t["status"] == "reused");
      elements.insert(t.at("ran_on").value("slurm_job", json()));
    }
  CHECK(elements == std::set<json>{"101_0", "101_1"});
  same_tables(out, kRef / "three");
  fs::remove_all(out);
  fs::remove_all(bin);
  fs::remove(log);
}

TEST_CASE("--plan N prints N shares that hold every heavy task once, and a bad --shard is a usage error") {
  const fs::path log = fresh("plan").string() + ".log";
  REQUIRE(sh(slosh_cmd("study --preset smoke --plan 3"), log) == 0);
  const std::string plan = slosh::read_text_file(log);
  INFO(plan);
  CHECK(count(plan, "\nshard ") == 3);
  for (const char* tank : {"rect", "circ"})
    for (const char* fill : {"67", "95"})
      for (const char* motion : {"northridge", "kobe", "ston", "banjaluka"}) {
        const std::string id = fmt::format("sph/{}-{}-{}", tank, fill, motion);
        CHECK_MESSAGE(count(plan, "  " + id + " ") == 1, id);
      }
  for (const char* bad : {"2/2", "1", "-1/3", "a/b", "0/0"}) {
    INFO("--shard " << bad);
    CHECK(sh(slosh_cmd(std::string("study --preset smoke --dry-run --shard ") + bad), log) == 2);
    CHECK(slosh::read_text_file(log).find("--shard") != std::string::npos);
  }
  fs::remove(log);
}
