#pragma once
// A uniformly sampled time series (ground acceleration in m/s^2 unless `units` says otherwise).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace slosh {

struct TimeSeries {
  double dt = 0.0;             ///< sample interval, s
  double t0 = 0.0;             ///< time of the first sample, s
  std::vector<double> values;  ///< samples
  std::string units = "m/s2";  ///< units of `values`

  std::size_t size() const { return values.size(); }
  double duration() const { return values.empty() ? 0.0 : dt * static_cast<double>(values.size() - 1); }
  double time(std::size_t i) const { return t0 + dt * static_cast<double>(i); }

  /// Linear interpolation at time t; zero outside the record (the ground is at rest before and after).
  double at(double t) const {
    if (values.empty() || dt <= 0.0) return 0.0;
    const double s = (t - t0) / dt;
    if (s < 0.0 || s > static_cast<double>(values.size() - 1)) return 0.0;
    const auto i = static_cast<std::size_t>(s);
    if (i + 1 >= values.size()) return values.back();
    const double f = s - static_cast<double>(i);
    return values[i] + f * (values[i + 1] - values[i]);
  }

  double peak_abs() const {
    double m = 0.0;
    for (double v : values) m = std::max(m, std::abs(v));
    return m;
  }
};

}  // namespace slosh
