// Fuzz target for the excitation spec ("none", "harmonic:a0=0.02g,f=0.4") and the accelerations with unit
// suffixes it reads ("0.6g", "300gal", also --scale-pga). A motion that parses has a finite positive
// amplitude and frequency, and is finite at any time.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slosh::fuzz::text(data, size);
  using slosh::solver::Excitation;
  try {
    const Excitation e = Excitation::parse(text);
    if (e.kind == Excitation::Kind::Harmonic) {
      FUZZ_CHECK(std::isfinite(e.a0) && e.a0 > 0.0);
      FUZZ_CHECK(std::isfinite(e.frequency) && e.frequency > 0.0);
    }
    for (double t : {0.0, 0.37, 1e3}) FUZZ_CHECK(std::isfinite(e.at(t)));
  } catch (const slosh::InputError&) {
  }
  try {
    FUZZ_CHECK(std::isfinite(slosh::parse_acceleration(text)));
  } catch (const slosh::InputError&) {
  }
  try {
    slosh::parse_accel_unit(text);
  } catch (const slosh::InputError&) {
  }
  return 0;
}
