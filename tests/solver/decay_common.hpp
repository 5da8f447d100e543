#pragma once
// Period and damping of the antisymmetric wall elevation s(t) = (eta_pos - eta_neg)/2 from its zero crossings
// and peaks (the antisymmetric part cancels the small still-level bias of the surface probe).
#include <cmath>
#include <vector>

namespace slosh::test {

struct Oscillation {
  double period = 0;  ///< mean full period from zero crossings, s
  int crossings = 0;
  double damping = 0;  ///< damping ratio from the logarithmic decrement of successive |peaks|
};

inline Oscillation measure_oscillation(const std::vector<double>& t, const std::vector<double>& s) {
  Oscillation o;
  std::vector<double> zc;
  for (std::size_t i = 1; i < s.size(); ++i)
    if ((s[i - 1] < 0) != (s[i] < 0))
      zc.push_back(t[i - 1] + (t[i] - t[i - 1]) * s[i - 1] / (s[i - 1] - s[i]));
  o.crossings = static_cast<int>(zc.size());
  if (zc.size() >= 2) o.period = 2.0 * (zc.back() - zc.front()) / static_cast<double>(zc.size() - 1);
  std::vector<double> peaks;
  for (std::size_t k = 0; k + 1 < zc.size(); ++k) {
    double m = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (t[i] > zc[k] && t[i] < zc[k + 1]) m = std::max(m, std::abs(s[i]));
    peaks.push_back(m);
  }
  if (peaks.size() >= 2) {
    // Successive half-period peaks: delta = ln(p_k / p_{k+1}) per half period; zeta = delta/(pi) for small
    // zeta.
    const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
    o.damping = delta / std::sqrt(3.14159265358979323846 * 3.14159265358979323846 + delta * delta);
  }
  return o;
}

}  // namespace slosh::test
