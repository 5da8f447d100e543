// Fuzz target for tank spec strings ("box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"). A spec that parses is
// valid and its canonical spec() parses back to the same tank; fill checks never throw anything else.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "slosh/common/tank.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = slosh::fuzz::text(data, size);
  try {
    const slosh::Tank t = slosh::Tank::parse(text);
    t.validate();
    const slosh::Tank u = slosh::Tank::parse(t.spec());
    FUZZ_CHECK(u.shape == t.shape && u.length == t.length && u.width == t.width && u.radius == t.radius &&
               u.height == t.height);
    for (double fill : {0.5 * t.height, t.height, -1.0}) {
      try {
        t.validate_fill(fill);
      } catch (const slosh::InputError&) {
      }
    }
  } catch (const slosh::InputError&) {
  }
  return 0;
}
