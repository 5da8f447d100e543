#pragma once
// Elastic response spectra of a ground acceleration (spectra.md §1). Public API (keep stable).
#include <vector>

#include "slosh/common/time_series.hpp"

namespace slosh::spectra {

enum class ShortPeriodMode { None, LinearSubstep, FftResample };
enum class SpectrumMethod { NigamJennings, Fft };

struct SpectrumOptions {
  std::vector<double> periods;                                    ///< s, > 0
  std::vector<double> dampings{0.05};                             ///< fractions of critical, in [0, 1)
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
/// NJ: oscillators advance 16 at a time in SIMD lanes, blocks run in parallel (slosh::parallel_for);
/// results do not depend on the thread count. Short periods (mode LinearSubstep): each step is divided
/// into ns = int(10 dt/T - 0.01) + 1 sub-steps of linearly interpolated excitation (Boore's ns rule),
/// which only refines the peak search (NJ is exact for linear excitation); FftResample: the record is
/// band-limited (FFT) upsampled by ns first. Fft method: spectra.md §1.5, zero-padded by
/// ln(100)/(zeta w) seconds (needs zeta > 0), evaluated serially (a cross-check, not the fast path).
std::vector<SpectrumPoint> response_spectrum(const TimeSeries& accel, const SpectrumOptions& options);

/// "none" | "linear-substep" | "fft-resample";  "nj" | "fft". Parsers throw InputError on other names.
std::string to_string(ShortPeriodMode m);
std::string to_string(SpectrumMethod m);
ShortPeriodMode parse_short_period_mode(const std::string& name);
SpectrumMethod parse_spectrum_method(const std::string& name);

/// Boore's number of sub-steps for period T at sample interval dt (spectra.md §1.6).
int substeps_for(double period, double dt);

/// RotD50 / RotD100 of PSA (m/s^2) for two horizontal components (Boore 2010): the displacement
/// responses are rotated, r = cos(th) u1 + sin(th) u2 for th = 0..179 deg, peaks taken per angle, then the
/// 50th / 100th percentile of the 180 peaks (numpy linear interpolation). NJ method with the options'
/// short-period mode. The components need the same dt; the shorter is padded with zeros.
struct RotDPoint {
  double damping = 0, period = 0;
  double rotd50_psa = 0, rotd100_psa = 0;  ///< m/s^2
};
std::vector<RotDPoint> rotd_spectrum(const TimeSeries& a1, const TimeSeries& a2,
                                     const SpectrumOptions& options);

/// Percentile of `v` with numpy's default linear interpolation (q in [0, 100]). `v` is sorted in place.
double percentile_linear(std::vector<double>& v, double q);

}  // namespace slosh::spectra
