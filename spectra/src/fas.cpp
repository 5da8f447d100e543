#include "slosh/spectra/fas.hpp"

#include <algorithm>
#include <cmath>

#include "fft_util.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/parallel.hpp"

namespace slosh::spectra {

FourierSpectrum fourier_amplitude(const TimeSeries& ts) {
  if (ts.size() < 2 || !(ts.dt > 0)) throw InputError("FAS: record needs >= 2 samples and dt > 0");
  const std::size_t n = ts.size();
  const auto X = detail::rfft(ts.values, n);
  FourierSpectrum s;
  s.freq.resize(X.size());
  s.amp.resize(X.size());
  for (std::size_t k = 0; k < X.size(); ++k) {
    s.freq[k] = static_cast<double>(k) / (static_cast<double>(n) * ts.dt);
    s.amp[k] = std::abs(X[k]) * ts.dt;
  }
  return s;
}

std::vector<double> konno_ohmachi(const std::vector<double>& f, const std::vector<double>& amp, double b,
                                  const std::vector<double>& fc) {
  if (f.size() != amp.size()) throw InputError("Konno-Ohmachi: frequency and amplitude sizes differ");
  if (!(b > 0)) throw InputError(fmt::format("Konno-Ohmachi: bandwidth b = {} must be positive", b));
  std::vector<double> out(fc.size(), 0.0);
  const double span = std::pow(10.0, 20.0 * 3.14159265358979323846 / b);  // window half-width factor
  parallel_for(fc.size(), 64, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t j = lo; j < hi; ++j) {
      const double c = fc[j];
      if (!(c > 0)) continue;
      const auto i0 = static_cast<std::size_t>(std::lower_bound(f.begin(), f.end(), c / span) - f.begin());
      const auto i1 = static_cast<std::size_t>(std::upper_bound(f.begin(), f.end(), c * span) - f.begin());
      double sw = 0, swa = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        if (!(f[i] > 0)) continue;
        const double x = b * std::log10(f[i] / c);
        const double w = std::abs(x) < 1e-6 ? 1.0 : std::pow(std::sin(x) / x, 4);
        sw += w;
        swa += w * amp[i];
      }
      out[j] = sw > 0 ? swa / sw : 0.0;
    }
  });
  return out;
}

}  // namespace slosh::spectra
