// Fuzz target for study files (TOML) and --set overrides. The input is parsed as a whole study file with
// the default and with an explicit preset; then each of its lines is applied as a --set override to a
// minimal valid study. A study that parses validates again and serialises its settings.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/study.hpp"

namespace pl = slosh::pipeline;

namespace {

const char* kMinimal = R"([[tank]]
name = "rect"
spec = "box:L=3,B=3,H=3"
[fills]
cases = [2.0]
[[motion]]
name = "m"
synth = { magnitude = 6.0, distance_km = 10, seed = 1 }
)";

void check(const pl::Study& s) {
  s.validate();
  (void)s.settings_json().dump();
  (void)pl::list_settings(s);
}

void parse(const std::string& text, const pl::StudyOptions& o) {
  try {
    check(pl::parse_study_text(text, "fuzz.toml", o));
  } catch (const slosh::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slosh::fuzz::text(data, size);
  parse(text, {});
  parse(text, {.preset = "smoke"});
  pl::StudyOptions o;
  for (const auto& line : slosh::split_lines(text)) o.overrides.push_back(line);
  if (o.overrides.size() <= 16) parse(kMinimal, o);
  return 0;
}
