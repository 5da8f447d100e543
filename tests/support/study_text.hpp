#pragma once
// The smallest valid study file the study tests and the bad-input catalogue edit one key of, and the edit.
#include <stdexcept>
#include <string>

namespace slosh::test {

/// One tank, one fill, one synthetic motion, solver.dx on line 12 (messages count lines from its first).
inline const std::string kSmallStudy = R"([study]
name = "t"
[[tank]]
name = "rect"
spec = "box:L=3,B=3,H=3"
[fills]
cases = [2.0]
[[motion]]
name = "m"
synth = { magnitude = 6.0, distance_km = 10, seed = 1 }
[solver]
dx = 0.1
)";

/// `text` with the first `from` replaced by `to`; a `from` not in the text is a mistake in the test.
inline std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("'" + from + "' not in the study text");
  return text.replace(at, from.size(), to);
}

}  // namespace slosh::test
