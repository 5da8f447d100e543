// End-to-end: `slosh study` as a user runs it. Validation (needs ../shared/records for the real-record case);
// budget: the smoke preset, a few minutes on 2 cores.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include "run_slosh.hpp"
#include "shared_data.hpp"
#include "slosh/common/io.hpp"
#include "temp_files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path fresh(const std::string& name) { return slosh::test::fresh_path("study-" + name); }

/// Runs the slosh binary with `args`; stderr goes to `err` (stdout beside it). Returns the exit status.
int run_slosh(const std::string& args, const fs::path& err) {
  return slosh::test::run_slosh(args, err.string() + ".out", err, 3600);
}

/// Rows of a CSV as maps column -> cell (no quoted commas in the columns we read).
std::vector<std::map<std::string, std::string>> rows(const fs::path& p) {
  std::vector<std::map<std::string, std::string>> out;
  const auto lines = slosh::read_lines(p);
  REQUIRE(!lines.empty());
  std::vector<std::string> head;
  std::stringstream hs(lines[0]);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::stringstream ss(lines[i]);
    std::map<std::string, std::string> r;
    std::size_t k = 0;
    for (std::string c; std::getline(ss, c, ',') && k < head.size(); ++k) r[head[k]] = c;
    for (; k < head.size(); ++k) r[head[k]] = "";  // trailing empty cells
    out.push_back(r);
  }
  return out;
}

}  // namespace

TEST_CASE("study smoke with the real records: every table row, real Kobe and Northridge, reuse on rerun") {
  const fs::path records = slosh::test::require_shared("records");
  const fs::path out = fresh("smoke"), err = out.string() + ".err";
  const std::string args = "study --preset smoke --quiet --threads 2 --records '" + records.string() +
                           "' --out '" + out.string() + "'";
  const int rc = run_slosh(args, err);
  MESSAGE("stderr: " << slosh::read_text_file(err));
  REQUIRE(rc == 0);
  const auto t1 = rows(out / "tables/table1.csv"), t2 = rows(out / "tables/table2.csv"),
             t3 = rows(out / "tables/table3.csv");
  // The bundled study: 4 motions x 2 tanks at 67 % (Table 1), 4 fills x 2 tanks (Table 2), 16 cases (Table
  // 3).
  CHECK(t1.size() == 8);
  CHECK(t2.size() == 8);
  CHECK(t3.size() == 16);
  for (const auto* t : {&t1, &t3})
    for (const auto& r : *t) {
      CHECK(r.at("status") == "ok");
      const bool real = r.at("motion") == "kobe" || r.at("motion") == "northridge";
      CHECK(r.at("motion_source") == (real ? "record" : "synthetic"));
    }
  for (const auto& r : t1)
    MESSAGE(r.at("tank") << " " << r.at("motion") << " r = " << r.at("corr_sph_analytic") << " (paper "
                         << r.at("corr_paper") << ")");
  // The 95 % cases keep the 0.15 m freeboard exactly (2.85 m is 9.5 layers of dx 0.3 m), and at this dx
  // (2h = 0.96 m) their roof cells are flagged, in the terminal, Table 3 and the report.
  const std::string e = slosh::read_text_file(err);
  CHECK(e.find("WARNING: cases rect-95-*: not resolved at dx = 0.3 m: 2h = 0.956 m > freeboard 0.150 m") !=
        std::string::npos);
  CHECK(e.find("WARNING: cases circ-95-*") != std::string::npos);
  CHECK(e.find("WARNING: cases rect-67-*") == std::string::npos);
  const json run = json::parse(slosh::read_text_file(out / "cases/rect-95-kobe/run.json"));
  CHECK(run["model_tank"]["still_depth_m"].get<double>() == doctest::Approx(2.85).epsilon(1e-12));
  CHECK(run["model_tank"]["freeboard_m"].get<double>() == doctest::Approx(0.15).epsilon(1e-9));
  for (const auto& r : t3) {
    const std::string which = r.at("tank") + "-" + r.at("fill_pct") + "-" + r.at("motion");
    CAPTURE(which);
    CHECK((r.at("roof_flag").find("2h = 0.956 m > freeboard 0.150 m") != std::string::npos) ==
          (r.at("fill_pct") == "95"));
    CHECK(!r.at("roof_sph_kN").empty());  // the number is kept beside the flag
  }
  const std::string html = slosh::read_text_file(out / "report.html");
  CHECK(html.find("Table 1") != std::string::npos);
  CHECK(html.find("Table 3") != std::string::npos);
  CHECK(html.find("roof interacts with still water at this resolution") != std::string::npos);
  std::size_t imgs = 0;
  for (std::size_t p = html.find("data:image/png;base64,"); p != std::string::npos;
       p = html.find("data:image/png;base64,", p + 1))
    ++imgs;
  CHECK(imgs == 10);  // Figs. 3, 4, 7, 8, 11-16
  // A second run reuses everything.
  REQUIRE(run_slosh(args, err) == 0);
  const json m = json::parse(slosh::read_text_file(out / "manifest.json"));
  std::size_t reused = 0;
  for (const auto& [id, t] : m["tasks"].items()) reused += t["status"] == "reused";
  CHECK(reused == m["tasks"].size());
  fs::remove_all(out);
  fs::remove(err);
  fs::remove(err.string() + ".out");
}

TEST_CASE("study without --records uses the synthetic fallbacks, loudly") {
  const fs::path out = fresh("fallback"), err = out.string() + ".err";
  // Only the motions and Fig. 3: the fallback decision is the motion stage's.
  const int rc =
      run_slosh("study --preset smoke --quiet --only 'motion/*' --out '" + out.string() + "'", err);
  const std::string e = slosh::read_text_file(err);
  MESSAGE("stderr: " << e);
  REQUIRE(rc == 0);
  CHECK(e.find("motion/kobe") != std::string::npos);
  CHECK(e.find("SYNTHETIC FALLBACK") != std::string::npos);
  const json m = json::parse(slosh::read_text_file(out / "manifest.json"));
  CHECK(m["tasks"]["motion/kobe"]["outputs"]["fallback"] == true);
  CHECK(m["tasks"]["motion/northridge"]["outputs"]["fallback"] == true);
  CHECK(m["tasks"]["motion/ston"]["outputs"]["fallback"] == false);
  CHECK(m["tasks"]["motion/ston"]["outputs"]["synthetic"] == true);
  CHECK(slosh::read_text_file(out / "motions/kobe.csv").find("SYNTHETIC FALLBACK") != std::string::npos);
  fs::remove_all(out);
  fs::remove(err);
  fs::remove(err.string() + ".out");
}

TEST_CASE("study: the damping check's free decay runs and reports its period and damping") {
  // The three-case study's tank with periods.damping_check on (the test presets turn it off): a
  // 0.3 m tilt released at dx = 0.3 m, 5 s. The fit reads only the wall elevations the stage loads.
  std::string text = slosh::read_text_file(fs::path(SLOSH_TEST_DATA) / "three-cases.toml");
  const std::string off = "damping_check = false";
  REQUIRE(text.find(off) != std::string::npos);
  text.replace(text.find(off), off.size(),
               "damping_check = true\nfree_decay_duration = 5.0\nfree_decay_amplitude = 0.3");
  const fs::path out = fresh("freedecay"), err = out.string() + ".err", toml = out.string() + ".toml";
  slosh::write_text_atomic(toml, text);
  const int rc = run_slosh("study '" + toml.string() +
                               "' --preset tests --quiet --only 'freedecay/*' --out '" + out.string() + "'",
                           err);
  MESSAGE("stderr: " << slosh::read_text_file(err));
  REQUIRE(rc == 0);
  const json m = json::parse(slosh::read_text_file(out / "manifest.json"));
  const json& fd = m["tasks"]["freedecay/rect-67"]["outputs"];
  CHECK(fd["crossings"].get<int>() >= 3);
  REQUIRE(fd.contains("period_s"));
  REQUIRE(fd.contains("damping_ratio"));
  CHECK(fd["period_s"].get<double>() > 0);
  CHECK(fd["damping_ratio"].get<double>() > 0);
  // The linear period it is measured against: w^2 = g k tanh(k D), k = pi / L (L = 3 m, D = 2 m).
  const double k = std::acos(-1.0) / 3.0, T1 = 2 * std::acos(-1.0) / std::sqrt(9.81 * k * std::tanh(2 * k));
  CHECK(fd["period_linear_s"].get<double>() == doctest::Approx(T1).epsilon(1e-9));  // g = 9.81 (units.hpp)
  CHECK(
      fd["period_error"].get<double>() ==
      doctest::Approx(fd["period_s"].get<double>() / fd["period_linear_s"].get<double>() - 1).epsilon(1e-12));
  // The three estimates that do not rest on the crossings (docs/solver.md section 8), as the report prints.
  for (const char* key : {"damping_shear_fit", "damping_eta_fit", "damping_energy"}) {
    CAPTURE(key);
    REQUIRE(fd.contains(key));
    CHECK(fd[key].get<double>() > 0);
  }
  fs::remove_all(out);
  for (const auto& f : {err, toml, fs::path(err.string() + ".out")}) fs::remove(f);
}

TEST_CASE("study: with a relaxed packing the cases of one tank and fill start from one relaxation") {
  // The three-case study on the accurate formulation's relaxed packing, 0.3 s of each motion, and its damping
  // check: a resonant pulse from the same relaxed state (the lattice's tilted state is not at rest).
  std::string text = slosh::read_text_file(fs::path(SLOSH_TEST_DATA) / "three-cases.toml");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"window = 1.0", "window = 0.3"},
        {"alpha = 0.01", "alpha = 0.01\nformulation = \"accurate\"\npacking = \"relaxed\""},
        {"damping_check = false", "damping_check = true\nfree_decay_duration = 3.0"}}) {
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
  }
  const fs::path out = fresh("packing"), err = out.string() + ".err", toml = out.string() + ".toml";
  slosh::write_text_atomic(toml, text);
  const std::string args =
      "study '" + toml.string() + "' --preset tests --quiet --only 'sph/*' --out '" + out.string() + "'";
  REQUIRE(run_slosh(args, err) == 0);
  const json m = json::parse(slosh::read_text_file(out / "manifest.json"));
  const json& pk = m["tasks"]["packing/rect-67"];
  CHECK(pk["status"] == "done");
  CHECK(pk["outputs"]["read"] == false);
  CHECK(pk["outputs"]["iterations"].get<int>() > 0);
  int cases = 0;
  for (const auto& [id, t] : m["tasks"].items()) {
    if (id.rfind("sph/", 0) != 0) continue;
    ++cases;
    CAPTURE(id);
    CHECK(t["status"] == "done");
    const json run = json::parse(slosh::read_text_file(out / "cases" / id.substr(4) / "run.json"));
    CHECK(run["packing"]["read_from_state_file"] == true);  // the packing task's key is each case's
    CHECK(run["packing"]["iterations"] == pk["outputs"]["iterations"]);
  }
  CHECK(cases == 3);
  // The damping check then reuses the relaxation: two cycles of 0.02 g at T1, 3 s of decay after them.
  std::string decay = args;
  decay.replace(decay.find("'sph/*'"), 7, "'freedecay/*'");
  REQUIRE(run_slosh(decay, err) == 0);
  const json again = json::parse(slosh::read_text_file(out / "manifest.json"));
  CHECK(again["tasks"]["packing/rect-67"]["status"] == "reused");
  const json& fd = again["tasks"]["freedecay/rect-67"]["outputs"];
  CHECK(fd["start"] == "pulse");
  const double T1 = fd["period_linear_s"].get<double>();
  CHECK(fd["duration_s"].get<double>() == doctest::Approx(3.0 + 2 * T1).epsilon(1e-12));
  CHECK(fd["from_s"].get<double>() == doctest::Approx(2.5 * T1).epsilon(1e-12));
  CHECK_FALSE(fd.contains("crossings"));  // no tilt to release
  const json frun = json::parse(slosh::read_text_file(out / "freedecay/rect-67/run.json"));
  CHECK(frun["packing"]["read_from_state_file"] == true);
  CHECK(frun["config"]["initial_tilt_m"] == 0.0);
  fs::remove_all(out);
  for (const auto& f : {err, toml, fs::path(err.string() + ".out")}) fs::remove(f);
}
