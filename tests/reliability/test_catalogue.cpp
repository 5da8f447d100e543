// Runs every probe of the bad-input catalogue (catalogue.cpp) through the slosh executable, as a user
// would, and checks docs/reliability.md lists exactly the catalogue's probes and scenarios.
#include <doctest/doctest.h>

#include <regex>
#include <set>
#include <string>

#include "catalogue.hpp"
#include "run_slosh.hpp"
#include "shared_data.hpp"
#include "slosh/common/io.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using namespace slosh::test;

namespace {

std::string subst(std::string s, const fs::path& dir) {
  for (auto at = s.find("{dir}"); at != std::string::npos; at = s.find("{dir}", at))
    s.replace(at, 5, dir.string());
  return s;
}

void run_probe(const Probe& p) {
  TempDir dir("probe-" + p.id);
  if (p.setup) p.setup(dir.path);
  std::vector<std::string> before;
  for (const auto& f : p.unchanged) before.push_back(slosh::read_text_file(dir / f));
  const fs::path out = p.stdout_to.empty() ? dir / "stdout.txt" : fs::path(p.stdout_to);
  const fs::path err = dir.path.string() + ".stderr";
  const int rc = run_slosh(subst(p.command, dir.path), out, err);
  const std::string e = slosh::read_text_file(err);
  const std::string o = p.stdout_to.empty() ? slosh::read_text_file(out) : "";
  fs::remove(err);
  INFO("probe ", p.id, ": slosh ", subst(p.command, dir.path), "\nstderr: ", e,
       "\nstdout: ", o.substr(0, 2000));
  CHECK(rc == p.exit_code);
  for (const auto& s : p.stderr_has)
    CHECK_MESSAGE(e.find(subst(s, dir.path)) != std::string::npos, subst(s, dir.path));
  for (const auto& s : p.stdout_has)
    CHECK_MESSAGE(o.find(subst(s, dir.path)) != std::string::npos, subst(s, dir.path));
  for (std::size_t i = 0; i < p.unchanged.size(); ++i)
    CHECK_MESSAGE(slosh::read_text_file(dir / p.unchanged[i]) == before[i], p.unchanged[i] << " was changed");
}

void run_kind(const std::string& kind) {
  std::size_t n = 0;
  for (const auto& p : catalogue())
    if (p.kind == kind) run_probe(p), ++n;
  REQUIRE(n > 0);
}

}  // namespace

TEST_CASE("catalogue: records") { run_kind("record"); }
TEST_CASE("catalogue: spectra") { run_kind("spectrum"); }
TEST_CASE("catalogue: command line") { run_kind("cli"); }
TEST_CASE("catalogue: simulate") { run_kind("simulate"); }
TEST_CASE("catalogue: outputs") { run_kind("output"); }
TEST_CASE("catalogue: study files") { run_kind("study"); }

TEST_CASE("catalogue: docs/reliability.md lists exactly the probes and scenarios that run") {
  std::string doc = slosh::read_text_file(source_dir() / "docs/reliability.md");
  const auto from = doc.find("\n## Bad-input catalogue");
  REQUIRE(from != std::string::npos);
  doc = doc.substr(from, doc.find("\n## ", from + 1) - from);
  std::set<std::string> listed;  // first cell of a table row: | `id` | ...
  const std::regex row(R"(\n\| `([a-z0-9.+-]+)` \|)");
  for (std::sregex_iterator it(doc.begin(), doc.end(), row), end; it != end; ++it)
    listed.insert((*it)[1].str());
  std::set<std::string> tested;
  for (const auto& p : catalogue()) CHECK_MESSAGE(tested.insert(p.id).second, "duplicate id " << p.id);
  for (const auto& s : scenario_ids()) CHECK_MESSAGE(tested.insert(s).second, "duplicate id " << s);
  for (const auto& id : tested)
    CHECK_MESSAGE(listed.count(id), id << " runs but is not in docs/reliability.md");
  for (const auto& id : listed)
    CHECK_MESSAGE(tested.count(id), id << " is in docs/reliability.md but runs nowhere");
}
