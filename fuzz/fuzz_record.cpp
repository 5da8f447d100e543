// Fuzz target for the record readers: SLOSH_FUZZ_FORMAT names the reader forced on the input (PeerAt2,
// Smc, Esm, TwoColumn); each input also goes through format detection. A record that reads must hold at
// least 2 finite samples at a sample interval inside the accepted range.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "fuzz_check.hpp"
#include "slosh/common/error.hpp"
#include "slosh/spectra/record.hpp"

namespace sp = slosh::spectra;

namespace {

void check(const sp::Record& r) {
  FUZZ_CHECK(r.accel.size() >= 2);
  FUZZ_CHECK(r.accel.dt >= 1e-6 && r.accel.dt <= 10.0);
  for (double v : r.accel.values) FUZZ_CHECK(std::isfinite(v));
}

void read(const std::string& text, const sp::ReadOptions& o, std::optional<sp::RecordFormat> f) {
  try {
    check(sp::parse_record(text, "fuzz-input", o, f));
  } catch (const slosh::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slosh::fuzz::text(data, size);
  sp::ReadOptions with;  // what a user adds for a bare file: units and a sample interval
  with.units = slosh::AccelUnit::G;
  with.dt = 0.01;
  read(text, {}, sp::RecordFormat::SLOSH_FUZZ_FORMAT);
  read(text, with, sp::RecordFormat::SLOSH_FUZZ_FORMAT);
  read(text, {}, std::nullopt);
  return 0;
}
