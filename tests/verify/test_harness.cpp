// Unit tests of the verification harness (pipeline/verify): judgement of rows, formatting, the
// verify.json schema, that a wrong expected value fails the run, --only filtering, and the signal analysis.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "internal.hpp"
#include "slosh/common/io.hpp"
#include "slosh/common/units.hpp"
#include "slosh/pipeline/verify.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph_common.hpp"
#include "temp_files.hpp"

namespace v = slosh::pipeline::verify;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) { return slosh::test::fresh_path("verify-test-" + name); }

v::Case toy_case(const std::string& id, double measured, double expected) {
  v::Case c;
  c.id = id;
  c.group = "toy";
  c.title = "toy " + id;
  c.run = [measured, expected](const v::CaseEnv&) {
    v::CaseOutput o;
    o.rows.push_back(v::rel_row("value", measured, expected, 1e-3, "m", "test"));
    return o;
  };
  return c;
}

v::VerifyOptions toy_options(const std::string& name) {
  v::VerifyOptions o;
  o.out_dir = temp_dir(name);
  o.threads = 2;
  o.quiet = true;
  o.plots = false;
  o.shared_dir = o.out_dir / "no-shared-here";
  return o;
}

}  // namespace

TEST_CASE("judge: rel, abs, min, max, info and NaN") {
  CHECK(v::rel_row("q", 1.0005, 1.0, 1e-3, "", "").status == v::Status::Pass);
  CHECK(v::rel_row("q", 1.002, 1.0, 1e-3, "", "").status == v::Status::Fail);
  CHECK(v::abs_row("q", 0.51, 0.5, 0.02, "", "").status == v::Status::Pass);
  CHECK(v::abs_row("q", 0.53, 0.5, 0.02, "", "").status == v::Status::Fail);
  CHECK(v::min_row("q", 0.96, 0.95, "", "").status == v::Status::Pass);
  CHECK(v::min_row("q", 0.94, 0.95, "", "").status == v::Status::Fail);
  CHECK(v::max_row("q", 1e-13, 1e-12, "", "").status == v::Status::Pass);
  CHECK(v::max_row("q", 2e-12, 1e-12, "", "").status == v::Status::Fail);
  CHECK(v::info_row("q", 0.07, 0.005, "", "").status == v::Status::Info);
  CHECK(v::rel_row("q", v::kNaN, 1.0, 1.0, "", "").status == v::Status::Fail);
  CHECK(v::min_row("q", v::kNaN, 0.0, "", "").status == v::Status::Fail);
}

TEST_CASE("case status: a case that judges nothing, or has an error, is not a pass") {
  std::vector<v::Row> info{v::info_row("q", 1, 1, "", "")};
  CHECK(v::case_status(info, "") == v::Status::Fail);
  std::vector<v::Row> ok{v::info_row("q", 1, 1, "", ""), v::rel_row("q", 1, 1, 0, "", "")};
  CHECK(v::case_status(ok, "") == v::Status::Pass);
  CHECK(v::case_status(ok, "boom") == v::Status::Fail);
  ok.push_back(v::abs_row("q", 2, 1, 0.5, "", ""));
  CHECK(v::case_status(ok, "") == v::Status::Fail);
}

TEST_CASE("row formatting shows status, numbers, tolerance and source") {
  v::Row r = v::rel_row("free-decay period", 1.998, 1.9903, 0.02, "s", "docs/analytic.md §2.2");
  const std::string line = v::format_row(r);
  CHECK(line.find("PASS") != std::string::npos);
  CHECK(line.find("1.998 s") != std::string::npos);
  CHECK(line.find("1.9903") != std::string::npos);
  CHECK(line.find("rel 0.02") != std::string::npos);
  CHECK(line.find("docs/analytic.md §2.2") != std::string::npos);
  r.measured = v::kNaN;
  r.status = v::judge(r);
  CHECK(v::format_row(r).find("FAIL") != std::string::npos);
}

TEST_CASE("verify.json schema and round trip") {
  v::VerifyReport rep;
  rep.level = v::Level::Full;
  rep.created = "2026-12-13T03:00:00Z";
  rep.threads = 2;
  v::CaseResult c;
  c.id = "a.b";
  c.group = "a";
  c.title = "t";
  c.rows = {v::rel_row("x", 1.0, 1.0, 0.1, "m", "s"), v::info_row("z", 0.07, 0.005, "", "w")};
  for (auto& r : c.rows) r.case_id = c.id;
  c.status = v::case_status(c.rows, "");
  rep.cases.push_back(c);
  v::CaseResult s;
  s.id = "a.skip";
  s.status = v::Status::Skipped;
  s.error = "skipped: no data";
  rep.cases.push_back(s);
  const auto j = v::to_json(rep);
  CHECK(j["schema"] == "slosh-verify/1");
  CHECK(j["level"] == "full");
  CHECK(j["ok"] == true);
  CHECK(j["summary"]["cases"] == 2);
  CHECK(j["summary"]["passed"] == 1);
  CHECK(j["summary"]["skipped"] == 1);
  CHECK(j["summary"]["rows_info"] == 1);
  REQUIRE(j["rows"].size() == 2);
  for (const char* k :
       {"case", "quantity", "measured", "expected", "tolerance", "check", "units", "source", "status"})
    CHECK(j["rows"][0].contains(k));
  CHECK(j["rows"][0]["check"] == "rel");
  CHECK(j["cases"][1]["status"] == "skipped");
  const auto back = v::report_from_json(nlohmann::json::parse(j.dump()));
  REQUIRE(back.cases.size() == 2);
  CHECK(back.cases[0].rows.size() == 2);
  CHECK(back.cases[0].rows[0].status == v::Status::Pass);
  CHECK(back.cases[1].status == v::Status::Skipped);
  CHECK(v::exit_code(back) == 0);
  CHECK_THROWS_AS(v::report_from_json(nlohmann::json{{"schema", "other"}}), slosh::InputError);
}

TEST_CASE("a deliberately wrong expected value makes the harness fail (exit code 1)") {
  const auto o = toy_options("wrong");
  const auto rep = v::run_cases({toy_case("toy.right", 1.0, 1.0), toy_case("toy.wrong", 1.0, 1.1)}, o);
  REQUIRE(rep.cases.size() == 2);
  CHECK(rep.cases[0].status == v::Status::Pass);
  CHECK(rep.cases[1].status == v::Status::Fail);
  CHECK_FALSE(rep.ok());
  CHECK(v::exit_code(rep) == 1);
  CHECK(v::format_table(rep).find("toy.wrong [FAILED]") != std::string::npos);
  // Both outputs written, and verify.json says which case failed.
  CHECK(fs::exists(o.out_dir / "verify.html"));
  const auto j = nlohmann::json::parse(slosh::read_text_file(o.out_dir / "verify.json"));
  CHECK(j["ok"] == false);
  CHECK(j["cases"][1]["status"] == "failed");
  fs::remove_all(o.out_dir);
}

TEST_CASE("a throwing case fails with its message, a case with missing shared data is skipped, not passed") {
  auto o = toy_options("throw");
  v::Case bad = toy_case("toy.throws", 1, 1);
  bad.run = [](const v::CaseEnv&) -> v::CaseOutput { throw std::runtime_error("numerics exploded"); };
  v::Case needs = toy_case("toy.needs-data", 1, 1);
  needs.shared_files = {"records/none.AT2"};
  const auto rep = v::run_cases({bad, needs}, o);
  CHECK(rep.cases[0].status == v::Status::Fail);
  CHECK(rep.cases[0].error.find("numerics exploded") != std::string::npos);
  CHECK(rep.cases[1].status == v::Status::Skipped);
  CHECK(rep.cases[1].error.find("none.AT2") != std::string::npos);
  CHECK(v::exit_code(rep) == 1);
  const auto rep2 = v::run_cases({needs}, o);
  CHECK(rep2.ok());
  CHECK(rep2.count(v::Status::Skipped) == 1);
  CHECK(rep2.count(v::Status::Pass) == 0);
  fs::remove_all(o.out_dir);
}

TEST_CASE("a whole-budget simulation runs after the others, on all threads") {
  // Two tiny 2D runs: side by side each would get one of the two threads; the whole-budget one runs after
  // the other, on both (run.json records the threads a run used).
  auto o = toy_options("whole");
  auto sim_case = [](const std::string& id, bool whole, int threads) {
    v::Case c;
    c.id = "toy." + id, c.group = "toy", c.title = id;
    c.sims = {{id, v::sph::config("box:L=0.6,B=0.6,H=0.6", 0.3, 2, 0.05, 0.05), whole}};
    c.run = [id, threads](const v::CaseEnv& env) {
      v::CaseOutput out;
      const double used = env.sim(id).run_json.at("config").at("threads").get<double>();
      out.rows.push_back(v::abs_row("threads", used, threads, 0.0, "", "runner"));
      return out;
    };
    return c;
  };
  const auto rep = v::run_cases({sim_case("whole", true, 2), sim_case("slot", false, 1)}, o);
  REQUIRE(rep.cases.size() == 2);
  CHECK(rep.cases[0].status == v::Status::Pass);
  CHECK(rep.cases[1].status == v::Status::Pass);
  const auto t_whole = fs::last_write_time(o.out_dir / "runs/whole/run.json"),
             t_slot = fs::last_write_time(o.out_dir / "runs/slot/run.json");
  CHECK(t_whole > t_slot);
  fs::remove_all(o.out_dir);
}

TEST_CASE("simulations of one relaxed packing relax once and share the state") {
  // Two runs of one small 3D tank on the accurate set (relaxed packing) that differ only in their motion;
  // whole-budget, so the second starts after the first has written the state.
  auto o = toy_options("packing");
  auto sim_case = [](const std::string& id, double a0) {
    v::Case c;
    c.id = "toy." + id, c.group = "toy", c.title = id;
    auto cfg = v::sph::config("box:L=0.8,B=0.8,H=0.6", 0.4, 3, 0.1, 0.02);
    cfg.formulation = "accurate";
    slosh::solver::apply_formulation(cfg, [](std::string_view) { return false; });
    cfg.excitation = slosh::solver::Excitation::harmonic(a0, 1.0);
    cfg.probe_inset = 0.05;  // m: the default lines at 2h and 3h do not fit this small tank
    c.sims = {{id, cfg, true}};
    c.run = [id](const v::CaseEnv& env) {
      v::CaseOutput out;
      const auto& pk = env.sim(id).run_json.at("packing");
      out.rows.push_back(
          v::info_row("read", pk.at("read_from_state_file").get<bool>() ? 1.0 : 0.0, 0.0, "", "test"));
      out.rows.push_back(v::info_row("iterations", pk.at("iterations").get<double>(), 0.0, "", "test"));
      return out;
    };
    return c;
  };
  const auto rep = v::run_cases({sim_case("first", 0.1), sim_case("second", 0.2)}, o);
  REQUIRE(rep.cases.size() == 2);
  REQUIRE(rep.cases[0].rows.size() == 2);
  REQUIRE(rep.cases[1].rows.size() == 2);
  CHECK(rep.cases[0].rows[0].measured + rep.cases[1].rows[0].measured == 1.0);  // one relaxed, one read
  CHECK(rep.cases[0].rows[1].measured == rep.cases[1].rows[1].measured);
  std::size_t states = 0;
  for (const auto& e : fs::directory_iterator(o.out_dir / "packing"))
    states += e.path().extension() == ".bin";
  CHECK(states == 1);
  fs::remove_all(o.out_dir);
}

TEST_CASE("--only: globs, substrings, comma lists") {
  CHECK(v::matches_only("sph.box2d.decay", ""));
  CHECK(v::matches_only("sph.box2d.decay", "box2d"));
  CHECK(v::matches_only("sph.box2d.decay", "sph.*.decay"));
  CHECK_FALSE(v::matches_only("sph.box3d.hydrostatic", "sph.*.decay"));
  CHECK(v::matches_only("spectra.F1-peer", "analytic.*,spectra.F?-*"));
  CHECK_FALSE(v::matches_only("kobe.box2d", "analytic.*,spectra.*"));
  std::size_t n = 0;
  for (const auto& c : v::catalogue(v::Level::Quick, "/nonexistent"))
    if (v::matches_only(c.id, "analytic.*")) {
      ++n;
      CHECK(c.group == "analytic");
    }
  CHECK(n == 3);
  auto o = toy_options("only");
  o.only = "no-such-case";
  CHECK_THROWS_AS(v::run_verify(o), slosh::InputError);
}

TEST_CASE("--data: none and shared split the catalogue by the files a case reads") {
  v::VerifyOptions o;
  o.shared_dir = "/nonexistent";
  const std::size_t all = v::select_cases(o).size();
  o.data = v::DataFilter::None;
  const auto none = v::select_cases(o);
  o.data = v::DataFilter::Shared;
  const auto shared = v::select_cases(o);
  CHECK(none.size() + shared.size() == all);
  CHECK(!none.empty());
  CHECK(!shared.empty());
  for (const auto& c : none) CHECK_MESSAGE(c.shared_files.empty(), c.id);
  for (const auto& c : shared) CHECK_MESSAGE(!c.shared_files.empty(), c.id);
  bool spectra_needs_data = false;  // the published spectra are under ../shared: never a "none" case
  for (const auto& c : shared) spectra_needs_data = spectra_needs_data || c.id == "spectra.F1-peer";
  CHECK(spectra_needs_data);
  CHECK_THROWS_AS(v::parse_data_filter("some"), slosh::InputError);
}

TEST_CASE("quick and full catalogues: unique ids, SPH cases present, full is finer") {
  const auto q = v::catalogue(v::Level::Quick, "/nonexistent"),
             f = v::catalogue(v::Level::Full, "/nonexistent");
  CHECK(q.size() >= 15);
  CHECK(f.size() > q.size());
  auto has = [](const std::vector<v::Case>& cs, const char* id) {
    bool found = false;
    for (const auto& c : cs) found = found || c.id == id;
    return found;
  };
  for (const char* id : {"spectra.F1-peer", "analytic.table2", "sph.box2d.decay", "sph.box3d.hydrostatic",
                         "sph.cyl3d.hydrostatic", "sph.box3d.decay-h", "sph.kernel", "sph.box2d.threads",
                         "sph.box2d.resume", "kobe.box2d", "kobe.box2d-0.6g"})
    CHECK_MESSAGE(has(q, id), id);
  // A simulation id shared by two cases must mean the same configuration (the runner refuses otherwise).
  for (const auto* cat : {&q, &f}) {
    std::map<std::string, nlohmann::json> sims;
    for (const auto& c : *cat)
      for (const auto& s : c.sims) {
        const auto cfg = v::sim_config_json(s.config);
        const auto [it, fresh] = sims.emplace(s.id, cfg);
        CHECK_MESSAGE((fresh || it->second == cfg), s.id);
      }
  }
  // 3D free decay at the paper's coefh, the cubic-spline rest case, the harmonic cases on the study's box and
  // Kobe at 0.6 g in 3D: full only (quick's budget; see cases_sph.cpp, cases_harmonic.cpp, cases_kobe.cpp).
  for (const char* id :
       {"sph.box3d.decay", "sph.cyl3d.decay", "sph.box3d.hydrostatic-cubic", "sph.box3d.harmonic-accurate",
        "sph.box3d.harmonic-paper", "kobe.box3d-0.6g", "kobe.box3d-0.6g-paper"}) {
    CHECK_MESSAGE(has(f, id), id);
    CHECK_MESSAGE(!has(q, id), id);
  }
  // The strong-motion pair: one record, the two formulations, the accurate one checked (shared data needed).
  for (const auto& c : f)
    if (c.id.starts_with("kobe.box3d-0.6g")) {
      CHECK(c.shared_files == std::vector<std::string>{"records/kobe_1995_KJMA_000.AT2"});
      REQUIRE(c.sims.size() == 1);
      CHECK(c.sims[0].config.formulation == (c.id.ends_with("-paper") ? "paper" : "accurate"));
      CHECK(c.sims[0].config.duration == 14.0);
      CHECK(c.sims[0].whole_budget);
    }
  // The roof at 95 %: one case per formulation, dx 0.1 and 0.07 m in that order (the coarser first, so
  // that a stopped run keeps it), full only.
  for (const char* id : {"kobe.box3d-95.roof", "kobe.box3d-95.roof-paper"}) {
    CHECK_MESSAGE(!has(q, id), id);
    REQUIRE_MESSAGE(has(f, id), id);
    const auto& c = *std::find_if(f.begin(), f.end(), [&](const auto& x) { return x.id == id; });
    REQUIRE(c.sims.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
      const auto& cfg = c.sims[i].config;
      CHECK(cfg.dx == (i == 0 ? 0.1 : 0.07));
      CHECK(cfg.fill == 2.85);
      CHECK(cfg.dim == 3);
      CHECK(cfg.formulation == (std::string(id).ends_with("-paper") ? "paper" : "accurate"));
      CHECK(c.sims[i].whole_budget);
    }
  }
  // Its 2D counterpart runs in CI (quick): accurate, L/dx = 60, the same 14 s, beside the other cases.
  for (const auto& c : q)
    if (c.id == "kobe.box2d-0.6g") {
      REQUIRE(c.sims.size() == 1);
      const auto& cfg = c.sims[0].config;
      CHECK(c.shared_files == std::vector<std::string>{"records/kobe_1995_KJMA_000.AT2"});
      CHECK(cfg.formulation == "accurate");
      CHECK(cfg.dim == 2);
      CHECK(cfg.dx == 0.05);
      CHECK(cfg.duration == 14.0);
      CHECK_FALSE(c.sims[0].whole_budget);
    }
  // The harmonic pair on the study's box: the two formulations at dx 0.1 m, 14 s, the accurate one checked
  // against docs/solver.md §8's bounds (correlation >= 0.98, peak within 5 %), the paper's reported.
  for (const auto& c : f)
    if (c.id.starts_with("sph.box3d.harmonic-")) {
      REQUIRE(c.sims.size() == 1);
      const auto& cfg = c.sims[0].config;
      CHECK(cfg.formulation == (c.id.ends_with("-paper") ? "paper" : "accurate"));
      CHECK(cfg.tank.spec() == "box:L=3,B=3,H=3");
      CHECK(cfg.fill == 2.0);
      CHECK(cfg.dx == 0.1);
      CHECK(cfg.duration == 14.0);
      CHECK(c.sims[0].whole_budget);
    }
}

TEST_CASE("check names: parse_check inverts to_string and refuses an unknown word") {
  for (v::Check c : {v::Check::Rel, v::Check::Abs, v::Check::AtLeast, v::Check::AtMost, v::Check::Info})
    CHECK(v::parse_check(v::to_string(c)) == c);
  CHECK_THROWS_AS(v::parse_check("relative"), slosh::InputError);
  // A case's stamped rows are read back through the same parser: an unknown check is an error, not "rel".
  const nlohmann::json row = {
      {"quantity", "q"}, {"measured", 1.0}, {"expected", nullptr}, {"check", "bogus"}};
  CHECK_THROWS_AS(v::row_from_fields(row), slosh::InputError);
  const auto back = v::row_from_fields(v::row_fields(v::abs_row("q", 1.5, 1.0, 0.5, "m", "src")));
  CHECK(back.check == v::Check::Abs);
  CHECK(back.measured == 1.5);
  CHECK(back.tolerance == 0.5);
}

TEST_CASE("free-decay analysis of a fast decay needs the lower hysteresis") {
  // zeta 0.25 (the 3D coarse decay's order): half-cycle peaks 1, 0.44, 0.20, 0.088 of the first. The default
  // hysteresis (10 % of the maximum) confirms three half cycles: two crossings, no period. At 5 % the fourth
  // counts: three crossings, the period and the log decrement of the two full half cycles.
  const double T = 1.0, zeta = 0.25, wd = 2 * slosh::kPi / T, w = wd / std::sqrt(1 - zeta * zeta);
  std::vector<double> t, y;
  for (int i = 0; i <= 300; ++i) {  // 0.5 .. 2.0 s, as the released tilt from T1/2
    t.push_back(0.5 + 0.005 * i);
    y.push_back(-0.02 * std::exp(-zeta * w * (t.back() - 0.5)) * std::cos(wd * (t.back() - 0.5)) +
                2e-5 * std::sin(91.0 * t.back()));
  }
  const auto f10 = v::fit_free_decay(t, y);
  CHECK(f10.crossings.size() == 2);
  CHECK(std::isnan(f10.period));
  const auto f5 = v::fit_free_decay(t, y, 0.05);
  REQUIRE(f5.crossings.size() == 3);
  CHECK(f5.period == doctest::Approx(T).epsilon(2e-3));
  CHECK(f5.damping == doctest::Approx(zeta).epsilon(0.02));
}

TEST_CASE("free-decay analysis recovers the period and damping of a damped cosine") {
  const double T = 2.0, zeta = 0.04, w = 2 * slosh::kPi / T / std::sqrt(1 - zeta * zeta);
  std::vector<double> t, y;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.01 * i);
    y.push_back(0.03 * std::exp(-zeta * w * t.back()) * std::cos(2 * slosh::kPi / T * t.back()) +
                1e-4 * std::sin(37.0 * t.back()));  // small noise near zero must not add crossings
  }
  const auto f = v::fit_free_decay(t, y);
  CHECK(f.crossings.size() == 10);
  CHECK(f.period == doctest::Approx(T).epsilon(1e-3));
  CHECK(f.damping == doctest::Approx(zeta).epsilon(0.02));
  CHECK(v::fit_power_law({0.1, 0.05, 0.025}, {0.04, 0.01, 0.0025}).order == doctest::Approx(2.0));
  CHECK(v::pearson({1, 2, 3, 4}, {2, 4, 6, 8}) == doctest::Approx(1.0));
  CHECK(v::glob_match("a*c?e", "abbbcde"));
  CHECK_FALSE(v::glob_match("a*c?e", "abbbce"));
}
