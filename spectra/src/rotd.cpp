// RotD50 / RotD100 (Boore 2010; docs/spectra.md §1.5): rotate the two displacement responses over 180 angles.
#include <algorithm>
#include <cmath>

#include "slosh/common/error.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/sdof.hpp"
#include "spectrum_internal.hpp"

namespace slosh::spectra {

namespace {

/// Peak |cos(th) u1 + sin(th) u2| for th = 0..179 deg.
std::vector<double> rotated_peaks(const std::vector<double>& u1, const std::vector<double>& u2) {
  std::vector<double> peaks(180);
  const std::size_t n = u1.size();
  for (int k = 0; k < 180; ++k) {
    const double th = kPi * k / 180.0, c = std::cos(th), s = std::sin(th);
    double m = 0.0;
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, std::abs(c * u1[i] + s * u2[i]));
    peaks[static_cast<std::size_t>(k)] = m;
  }
  return peaks;
}

}  // namespace

std::vector<RotDPoint> rotd_spectrum(const TimeSeries& a1, const TimeSeries& a2,
                                     const SpectrumOptions& options) {
  options.validate(a1.size() >= a2.size() ? a1 : a2);  // the shorter is zero-padded to the longer
  if (options.method != SpectrumMethod::NigamJennings)
    throw InputError("RotD: only the nj method is supported");
  if (std::abs(a1.dt - a2.dt) > 1e-9 * a1.dt)
    throw InputError(fmt::format("RotD: the components have different dt ({} s and {} s)", a1.dt, a2.dt));
  const std::size_t n = std::max(a1.size(), a2.size());
  std::vector<double> x1 = a1.values, x2 = a2.values;
  x1.resize(n, 0.0);
  x2.resize(n, 0.0);
  const auto osc = detail::oscillators(options, a1.dt);
  std::vector<RotDPoint> out(osc.size());
  parallel_for(osc.size(), 1, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t j = lo; j < hi; ++j) {
      const auto& o = osc[j];
      const double w = 2.0 * kPi / o.period, h = a1.dt / o.ns;
      std::vector<double> u1, u2;
      sdof_response(detail::excitation_for(x1, o.ns, options.short_period), h, w, o.damping, &u1, nullptr);
      sdof_response(detail::excitation_for(x2, o.ns, options.short_period), h, w, o.damping, &u2, nullptr);
      auto peaks = rotated_peaks(u1, u2);
      const double d50 = percentile_linear(peaks, 50.0), d100 = percentile_linear(peaks, 100.0);
      out[o.index] = {o.damping, o.period, w * w * d50, w * w * d100};
    }
  });
  return out;
}

}  // namespace slosh::spectra
