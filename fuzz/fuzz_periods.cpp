// Fuzz target for the period lists of `slosh spectrum --periods` and processing.spectrum_periods
// ("0.1,0.5,2", "0.01:20:100", the lines of an @FILE) and for damping lists. What parses is at most
// kMaxPeriods positive finite periods; checking it against a record never throws anything but InputError.
// An input starting with '@' names a file: only regular files of at most 640 kB are read, so the fuzzer
// reaches the checks of any path (too long, missing, a folder, a device) and never blocks.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "slosh/common/io.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/spectrum_io.hpp"

namespace sp = slosh::spectra;

namespace {

void check(const std::vector<double>& periods) {
  FUZZ_CHECK(!periods.empty() && periods.size() <= sp::kMaxPeriods);
  for (double t : periods) FUZZ_CHECK(std::isfinite(t) && t > 0.0);
  slosh::TimeSeries a;
  a.dt = 0.01;
  a.values.assign(64, 1.0);
  sp::SpectrumOptions o;
  o.periods = periods;
  try {
    o.validate(a);
    for (double t : periods) FUZZ_CHECK(sp::substeps_for(t, a.dt) <= sp::kMaxSubsteps);
  } catch (const slosh::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slosh::fuzz::text(data, size);
  try {
    check(sp::parse_periods(text));
  } catch (const slosh::InputError&) {
  }
  try {
    const auto v = sp::parse_period_lines(slosh::split_lines(text), "fuzz-input");
    FUZZ_CHECK(v.size() <= sp::kMaxPeriods);
    for (double t : v) FUZZ_CHECK(std::isfinite(t));
  } catch (const slosh::InputError&) {
  }
  try {
    const auto z = sp::parse_dampings(text);
    FUZZ_CHECK(!z.empty() && z.size() <= sp::kMaxDampings);
    for (double x : z) FUZZ_CHECK(x >= 0.0 && x < 1.0);
  } catch (const slosh::InputError&) {
  }
  return 0;
}
