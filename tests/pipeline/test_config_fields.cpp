// SimulationConfig's field table (solver/config_fields.hpp) against what is derived from it: every row is
// in run.json's config (to_json), result_json() holds exactly the rows that can change a result, every row
// is an option of `slosh simulate`, every study-key row is a study key that sets the solver's field, and
// each row's own check rejects a value outside it with the row's message.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "run_slosh.hpp"
#include "slosh/common/error.hpp"
#include "slosh/pipeline/study.hpp"
#include "slosh/solver/config_fields.hpp"
#include "temp_files.hpp"

using namespace slosh::solver;
using slosh::pipeline::Study;

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The value a study key takes when it is set to something else than its default, as TOML text, and the
/// JSON the solver's to_json() then holds for the field.
std::pair<std::string, nlohmann::json> other_value(const ConfigField& f) {
  return std::visit(
      [](auto mem) -> std::pair<std::string, nlohmann::json> {
        using T = std::remove_reference_t<decltype(std::declval<SimulationConfig&>().*mem)>;
        if constexpr (std::is_same_v<T, double>)
          return {"0.375", 0.375};
        else if constexpr (std::is_same_v<T, int>)
          return {"7", 7};
        else if constexpr (std::is_same_v<T, bool>)
          return {"true", true};
        else if constexpr (std::is_same_v<T, std::string>)
          return {"\"other\"", "other"};
        else if constexpr (std::is_same_v<T, std::vector<double>>)
          return {"[0.5, 0.75]", {0.5, 0.75}};
        else
          return {"", nullptr};  // no study key of this type (settings.cpp refuses it)
      },
      f.member);
}

std::set<std::string> study_keys() {
  std::set<std::string> keys;
  for (const auto& [k, v] : slosh::pipeline::list_settings(Study{})) keys.insert(k);
  return keys;
}

}  // namespace

TEST_CASE("config table: every field is in to_json once, result_json holds the ones that change a result") {
  const SimulationConfig c;
  const auto j = c.to_json(), r = c.result_json();
  std::set<std::string_view> names, keys;
  for (const auto& f : config_fields()) {
    CAPTURE(f.name);
    CHECK(names.insert(f.name).second);
    CHECK(keys.insert(f.json).second);
    CHECK(j.contains(std::string(f.json)));
    CHECK(r.contains(std::string(f.json)) == (f.affects != Affects::Nothing));
    CHECK(find_config_field(f.name) == &f);
  }
  // The derived h_m, c0_m_s and the excitation's motion_detail besides the rows.
  CHECK(j.size() == config_fields().size() + 3);
}

TEST_CASE("config table: every field is an option of slosh simulate") {
  slosh::test::TempDir d("config-cli");
  REQUIRE(slosh::test::run_slosh("simulate --help", d / "out", d / "err", 60) == 0);
  const std::string help = read_all(d / "out");
  for (const auto& f : config_fields()) {
    CAPTURE(f.name);
    // "  --dx FLOAT=0.05   ..." or "  --quiet   ..." in CLI11's option list.
    CHECK(help.find("  " + f.option() + " ") != std::string::npos);
  }
}

TEST_CASE("config table: every study-key field is a study key that sets the solver's field") {
  const auto keys = study_keys();
  const SimulationConfig plain;
  for (const auto& f : config_fields()) {
    CAPTURE(f.name);
    const std::string key = "solver." + std::string(f.name);
    if (f.study != StudyUse::Key) {
      CHECK(!f.study_note.empty());  // what sets it instead, or why it is not a study key
      if (f.study == StudyUse::Default) CHECK(keys.count(key) == 0);
      CHECK(Study{}.solver.config.to_json().at(std::string(f.json)) ==
            plain.to_json().at(std::string(f.json)));
      continue;
    }
    REQUIRE(keys.count(key) == 1);
    const auto [text, expect] = other_value(f);
    REQUIRE(!text.empty());
    Study s;
    const auto before = s.solver.config.to_json();
    slosh::pipeline::apply_override(s, key + "=" + text, "--set");
    auto after = s.solver.config.to_json();
    CHECK(after.at(std::string(f.json)) == expect);
    after[std::string(f.json)] = before.at(std::string(f.json));
    for (const char* derived : {"h_m", "c0_m_s"}) after[derived] = before.at(derived);
    CHECK(after == before);  // that field alone
    // The study's default is SimulationConfig's unless the row gives its own (and says why).
    if (f.study_default.empty())
      CHECK(before.at(std::string(f.json)) == plain.to_json().at(std::string(f.json)));
    else
      CHECK(before.at(std::string(f.json)) != plain.to_json().at(std::string(f.json)));
  }
}

TEST_CASE("config table: each field's own check rejects a value outside it with the field's message") {
  for (const auto& f : config_fields()) {
    CAPTURE(f.name);
    SimulationConfig c;
    CHECK_NOTHROW(check_field(f, c));  // the defaults pass
    if (f.check.kind == FieldCheck::Kind::None) continue;
    std::visit(
        [&](auto mem) {
          using T = std::remove_reference_t<decltype(c.*mem)>;
          if constexpr (std::is_same_v<T, std::string>) {
            c.*mem = "no-such-choice";
          } else if constexpr (std::is_arithmetic_v<T>) {
            const double below = std::isfinite(f.check.lo) ? f.check.lo - 1.0 : -HUGE_VAL;
            c.*mem = static_cast<T>(std::isfinite(f.check.hi) ? f.check.hi + 1.0 : below);
            if constexpr (std::is_floating_point_v<T>) c.*mem = std::nan("");  // not finite
          }
        },
        f.member);
    std::string what;
    try {
      c.validate();
    } catch (const slosh::InputError& e) {
      what = e.what();
    }
    // validate() stops at this field (the rows before it pass on the defaults) with its message.
    CHECK(what.rfind(std::string(f.name) + ": ", 0) == 0);
    CHECK(what.find(std::string(f.check.message).substr(0, f.check.message.find('{'))) != std::string::npos);
  }
}
