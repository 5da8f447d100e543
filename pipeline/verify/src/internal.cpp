// Small utilities of the verification cases (internal.hpp).
#include <cmath>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/common/units.hpp"

namespace slosh::pipeline::verify {

nlohmann::json sim_config_json(const solver::SimulationConfig& c) { return c.result_json(); }

double j1p_zero(int n) {
  auto d = [](double x) { return std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x; };
  // The n-th zero of J1' lies in ((n - 0.5) pi - 0.4, (n + 0.25) pi) (they interlace with the zeros of J1).
  double lo = n == 1 ? 1.0 : (n - 0.5) * kPi - 0.4, hi = (n + 0.25) * kPi;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((d(lo) > 0) == (d(mid) > 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

std::string id_number(double v) {
  std::string s = fmt::format("{}", v);
  for (auto& c : s)
    if (c == '.') c = 'p';
  return s;
}

}  // namespace slosh::pipeline::verify
