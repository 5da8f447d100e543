// Study files: the bundled study, presets, overrides, and the errors for bad input (file, line, key).
#include <doctest/doctest.h>

#include <algorithm>

#include "shared_data.hpp"
#include "slosh/common/error.hpp"
#include "slosh/pipeline/study.hpp"
#include "stages.hpp"
#include "study_error.hpp"

using namespace slosh::pipeline;

namespace {

const char* kMinimal = R"(
[study]
name = "t"

[[tank]]
name = "rect"
spec = "box:L=3,B=3,H=3"

[fills]
cases = [2.0]

[[motion]]
name = "kobe"
file = "kobe.AT2"
fallback = { synth = { magnitude = 6.9, distance_km = 10, seed = 7 } }

[solver]
dx = 0.2
)";

using slosh::test::study_error;

}  // namespace

TEST_CASE("study: the bundled paper study parses with every preset") {
  const auto file = slosh::test::source_dir() / "data/studies/paper.toml";
  for (const char* preset : {"quick", "quick-paper", "paper", "smoke", "paper-accurate"}) {
    const Study s = parse_study(file, {.preset = preset});
    CHECK(s.tanks.size() == 2);
    CHECK(s.case_fills == std::vector<double>{2.00, 2.85});
    CHECK(s.period_fills == std::vector<double>{1.00, 2.00, 2.55, 2.85});
    REQUIRE(s.motions.size() == 4);
    CHECK(s.motion("northridge").units == "m/s2");
    CHECK(s.motion("northridge").fallback.has_value());
    CHECK(s.motion("kobe").fallback->magnitude == 6.9);
    CHECK(s.motion("ston").synth->magnitude == 6.0);
    CHECK(s.motion("banjaluka").synth->distance_km == 7.0);
    CHECK(s.processing.spectrum_damping == 0.005);
  }
  CHECK(parse_study(file, {.preset = "paper"}).solver.config.dx == 0.05);
  CHECK(parse_study(file, {.preset = "quick"}).solver.config.dx > 0.05);
}

TEST_CASE("study: defaults, a preset and --set overrides apply in that order") {
  Study s = parse_study_text(kMinimal, "s.toml", {.preset = "paper"});
  CHECK(s.solver.config.dx == 0.05);  // the preset overrides the file
  s = parse_study_text(kMinimal, "s.toml",
                       {.preset = "paper", .overrides = {"solver.dx=0.1", "solver.dx = 0.12"}});
  CHECK(s.solver.config.dx == 0.12);  // the last --set wins
  s = parse_study_text(kMinimal, "s.toml",
                       {.overrides = {"fills.cases=[1.0, 2.5]", "motion.kobe.file=other.AT2",
                                      "motion.kobe.fallback.synth.seed=9", "processing.scale_pga=0.3g",
                                      "tank.rect.spec=box:L=2,B=1,H=3"}});
  CHECK(s.case_fills == std::vector<double>{1.0, 2.5});
  CHECK(s.motion("kobe").file == "other.AT2");
  CHECK(s.motion("kobe").fallback->seed == 9);
  CHECK(s.processing.scale_pga == "0.3g");
  CHECK(s.tanks[0].tank.length == 2.0);
  CHECK(s.analytic.damping == 0.005);  // untouched default
}

TEST_CASE("study: solver.formulation applies its settings where no layer gave the key") {
  // The file sets alpha; the formulation fills in the rest of its set, and --set still wins over both. A
  // preset of the file's own that gives dx only (the built-in quick carries the accurate set itself).
  const std::string text =
      std::string(kMinimal) + "formulation = \"accurate\"\nalpha = 0.02\n[presets.bare.solver]\ndx = 0.2\n";
  Study s = parse_study_text(text, "s.toml", {.preset = "bare", .overrides = {"solver.xsph=0.25"}});
  const auto& c = s.solver.config;
  CHECK(c.alpha == 0.02);
  CHECK(c.xsph == 0.25);
  CHECK(c.kernel == "wendland-c2");
  CHECK(c.boundary == "adami");
  CHECK(c.delta == 0.1);  // the set's
  CHECK(std::count(s.applied.begin(), s.applied.end(), "solver.boundary = adami (formulation accurate)") ==
        1);
  // The built-in presets on it: quick (the default) and paper-accurate are accurate, quick-paper and paper
  // keep the paper's terms.
  s = parse_study_text(kMinimal, "s.toml", {.preset = "quick"});
  CHECK(s.solver.config.formulation == "accurate");
  CHECK(s.solver.config.boundary == "adami");
  CHECK(s.solver.config.dx == 0.15);  // L/dx = 20 in the 3 m box
  CHECK(s.solver.config.integrator == "verlet");
  // A file that gives the paper's terms, as the bundled study does: the accurate presets replace them.
  const std::string paper_terms = std::string(kMinimal) +
                                  "kernel = \"cubic-spline\"\ncoefsound = 35.0\nalpha = 0.1\ndelta = 0.0\n"
                                  "integrator = \"predictor-corrector\"\n";
  for (const char* preset : {"quick", "paper-accurate"}) {
    CAPTURE(preset);
    const auto& q = parse_study_text(paper_terms, "s.toml", {.preset = preset}).solver.config;
    CHECK(q.kernel == "wendland-c2");
    CHECK(q.coefsound == 15.0);
    CHECK(q.alpha == 0.0025);  // 3D: the set on its relaxed packing
    CHECK(q.packing == "relaxed");
    CHECK(q.delta == 0.1);
    CHECK(q.density_diffusion == "fourtakas");
    CHECK(q.wall_impedance == 64.0);
  }
  s = parse_study_text(kMinimal, "s.toml", {.preset = "paper-accurate"});
  CHECK(s.solver.config.boundary == "adami");
  CHECK(s.solver.config.alpha == 0.0025);
  CHECK(s.solver.config.dx == 0.05);
  for (const char* preset : {"paper", "quick-paper"}) {
    CAPTURE(preset);
    s = parse_study_text(kMinimal, "s.toml", {.preset = preset});
    CHECK(s.solver.config.formulation == "paper");
    CHECK(s.solver.config.boundary == "dynamic");
    CHECK(s.solver.config.kernel == "cubic-spline");
  }
  CHECK(s.solver.config.dx == 0.2);  // quick-paper: the former quick preset
  s = parse_study_text(kMinimal, "s.toml", {.preset = "paper"});
  CHECK(s.solver.config.kernel == "cubic-spline");
  CHECK(study_error(std::string(kMinimal) + "formulation = \"exact\"\n").find("formulation") !=
        std::string::npos);
}

TEST_CASE("study: a case whose liquid left the tank, or whose roof touches still water, says why") {
  using slosh::pipeline::detail::containment_limit, slosh::pipeline::detail::resolution_limit;
  CHECK(containment_limit(0.0).empty());
  CHECK(containment_limit(3.0).starts_with("3 liquid particles beyond the tank's inner surface at times"));
  CHECK(resolution_limit(0.15, 0.075, 0.05).empty());  // 2h = freeboard: resolved
  CHECK(resolution_limit(0.15, 0.239, 0.15) ==
        "not resolved at dx = 0.15 m: 2h = 0.478 m > freeboard 0.150 m");
}

TEST_CASE("study: a study file may define or extend presets") {
  const std::string text = std::string(kMinimal) + R"(
[presets.tiny]
notes = "for this test"
[presets.tiny.solver]
dx = 0.4
window = 1.5
)";
  const Study s = parse_study_text(text, "s.toml", {.preset = "tiny"});
  CHECK(s.solver.config.dx == 0.4);
  CHECK(s.solver.window == 1.5);
  CHECK(s.preset_notes["tiny"] == "for this test");
  CHECK(parse_study_text(text, "s.toml", {.preset = "quick"}).solver.config.dx != 0.4);
}

TEST_CASE("study errors name the file, line and key") {
  auto with = [](const std::string& extra) { return std::string(kMinimal) + extra; };
  // kMinimal is 18 lines (the first empty), so appended text starts at line 19.
  CHECK(study_error(with("dxx = 1\n")) == "s.toml:19: unknown key 'dxx' in [solver]");
  CHECK(study_error(with("[solverx]\na = 1\n")).find("s.toml:19: unknown key 'solverx'") == 0);
  CHECK(study_error(with("cfl = \"big\"\n")) == "s.toml:19: solver.cfl: expected a number, got a string");
  CHECK(study_error(with("[analytic]\nmodes = 2.5\n")) == "s.toml:20: analytic.modes: expected an integer");
  CHECK(study_error(with("[[motion]]\nname = \"x\"\nsynth = { magnitude = 6, distance = 3 }\n"))
            .find("s.toml:21: motion.synth: unknown key 'distance' in synth") == 0);
  CHECK(study_error(with("[[motion]]\nname = \"y\"\nfiel = \"a\"\n"))
            .find("s.toml:21: unknown key 'fiel' in [[motion]]") == 0);
  CHECK(study_error("[[tank]]\nname = \"t\"\nspec = \"box:L=3\"\n").find("s.toml:3: tank.spec: tank spec") ==
        0);
  CHECK(study_error("a = [1,\n").find("s.toml:") == 0);  // TOML syntax error with its position
  // Values checked by validate() name the key.
  CHECK(study_error(with("[processing]\nbaseline = \"cubic\"\n")).find("processing.baseline") !=
        std::string::npos);
  CHECK(study_error(std::string(kMinimal), {.overrides = {"fills.cases=[3.5]"}}).find("above the roof") !=
        std::string::npos);
  CHECK(study_error(kMinimal, {.overrides = {"solver.dxx=1"}}).find("unknown setting 'solver.dxx'") !=
        std::string::npos);
  CHECK(study_error(kMinimal, {.overrides = {"solver.dx"}}).find("not KEY=VALUE") != std::string::npos);
  CHECK(study_error(kMinimal, {.preset = "nope"}).find("unknown preset 'nope'") != std::string::npos);
  CHECK(study_error(kMinimal, {.overrides = {"motion.kobe.synth.magnitude=6"}}).find("exactly one of file") !=
        std::string::npos);
}
