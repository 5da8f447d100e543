// Study files on the bad inputs of docs/reliability.md: semantic errors name the file, line and key; a
// value in the study file wins over the default preset, --preset wins over the file, and `applied` lists
// what the preset changed and what it did not.
#include <doctest/doctest.h>

#include <string>

#include "slosh/common/error.hpp"
#include "slosh/pipeline/study.hpp"
#include "study_error.hpp"
#include "study_text.hpp"

using namespace slosh::pipeline;

namespace {

const std::string& kStudy = slosh::test::kSmallStudy;  // line numbers below count from its first

using slosh::test::study_error;

bool applied_has(const Study& s, const std::string& text) {
  for (const auto& a : s.applied)
    if (a.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("study: semantic errors found after parsing name the file, line and key") {
  CHECK(study_error(slosh::test::with(kStudy, "cases = [2.0]", "cases = [2.0, -2]")) ==
        "s.toml:7: fills.cases[1]: fill depth -2 m must be positive (tank 'rect', line 3)");
  CHECK(study_error(slosh::test::with(kStudy, "cases = [2.0]", "cases = [2.0, 2.0]")) ==
        "s.toml:7: fills.cases: 2 m and 2 m are both 67 % of tank 'rect' (each fill must be a different "
        "percent: it "
        "names the case)");
  CHECK(study_error(slosh::test::with(kStudy, "cases = [2.0]", "cases = [2.0, 2.001]"))
            .find("both 67 % of tank 'rect'") != std::string::npos);
  CHECK(study_error(slosh::test::with(kStudy, "dx = 0.1", "dx = 0.0")) ==
        "s.toml:12: solver.dx: must be positive (m)");
  CHECK(study_error(std::string(kStudy) + "[processing]\nspectrum_periods = \"abc\"\n") ==
        "s.toml:14: processing.spectrum_periods: --periods abc: 'abc' is not a number");
  CHECK(study_error(std::string(kStudy) + "[processing]\nscale_pga = \"-1g\"\n") ==
        "s.toml:14: processing.scale_pga: must be positive or \"none\"");
  CHECK(study_error(std::string(kStudy) + "[[tank]]\nname = \"rect\"\nspec = \"box:L=2,B=2,H=3\"\n") ==
        "s.toml:13: [[tank]] 'rect': name given twice");
  CHECK(study_error(kStudy, {.overrides = {"solver.dx=-1"}}) == "--set: solver.dx: must be positive (m)");
}

TEST_CASE("study: a study file's value wins over the default preset, --preset wins over the file") {
  const Study implicit = parse_study_text(kStudy, "s.toml");
  CHECK(implicit.preset == "quick");
  CHECK(implicit.solver.config.dx == 0.1);  // the file's, not quick's 0.15
  CHECK(implicit.solver.window == 10.0);    // the file is silent: quick's
  CHECK(applied_has(implicit, "solver.dx = 0.1 (s.toml:12; kept over preset quick's 0.15"));
  CHECK(applied_has(implicit, "solver.window = 10 (preset quick; was 0 (default))"));

  const Study given = parse_study_text(kStudy, "s.toml", {.preset = "quick"});
  CHECK(given.solver.config.dx == 0.15);
  CHECK(applied_has(given, "solver.dx = 0.15 (preset quick; was 0.1, s.toml:12)"));
  CHECK(given.at_key("solver.dx") == "preset quick: solver.dx");

  // An invalid file value is reported even when the given preset would replace it.
  CHECK(study_error(slosh::test::with(kStudy, "dx = 0.1", "dx = 0.0"), {.preset = "quick"}) ==
        "s.toml:12: solver.dx: must be positive (m)");
}

TEST_CASE("study: a --set value that is not valid UTF-8 is an input error (found by fuzz_study)") {
  CHECK(study_error(kStudy, {.overrides = {"study.title=caf\xe9"}}) ==
        "--set: study.title: the value is not valid UTF-8 text");
  CHECK(parse_study_text(kStudy, "s.toml", {.overrides = {"study.title=caf\xc3\xa9"}}).title ==
        "caf\xc3\xa9");
}
