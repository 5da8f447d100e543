#pragma once
// Elastic response spectra of a ground acceleration (spectra.md §1). Public API (keep stable).
#include <vector>

#include "slosh/common/time_series.hpp"

namespace slosh::spectra {

enum class ShortPeriodMode { None, LinearSubstep, FftResample };
enum class SpectrumMethod { NigamJennings, Fft };

struct SpectrumOptions {
  std::vector<double> periods;                           ///< s, > 0
  std::vector<double> dampings{0.05};                    ///< fractions of critical, in [0, 1)
  ShortPeriodMode short_period = ShortPeriodMode::LinearSubstep;  ///< PEER-compatible default
  SpectrumMethod method = SpectrumMethod::NigamJennings;
  void validate() const;
};

/// One (damping, period) ordinate. SI: m, m/s, m/s^2.
struct SpectrumPoint {
  double damping = 0, period = 0;
  double sd = 0, sv = 0, sa = 0;  ///< max |u|, max |u'|, max |u'' + a_g|
  double psv = 0, psa = 0;        ///< w SD, w^2 SD
};

/// All ordinates, damping-major then period order. `accel` in m/s^2.
std::vector<SpectrumPoint> response_spectrum(const TimeSeries& accel, const SpectrumOptions& options);

}  // namespace slosh::spectra
