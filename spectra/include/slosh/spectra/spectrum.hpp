#pragma once
// Elastic response spectra of a ground acceleration (docs/spectra.md §1). Public API (keep stable).
#include <cstddef>
#include <string>
#include <vector>

#include "slosh/common/time_series.hpp"

namespace slosh::spectra {

enum class ShortPeriodMode { None, LinearSubstep, FftResample };
enum class SpectrumMethod { NigamJennings, Fft };

/// Limits on what one spectrum computes (they bound its memory and time whatever the input).
inline constexpr std::size_t kMaxPeriods = 10000;  ///< periods per spectrum (PEER publishes 111)
inline constexpr std::size_t kMaxDampings = 100;   ///< damping ratios per spectrum
/// Sub-steps per sample at most (Boore's ns rule gives 100 at T = dt/10, where SA has long reached PGA).
inline constexpr int kMaxSubsteps = 100;
/// Samples of one sub-stepped (or zero-padded) excitation at most: 2^23 doubles = 64 MiB.
inline constexpr std::size_t kMaxSubsampled = std::size_t{1} << 23;

/// The periods a record supports, s. Below `min` Boore's ns rule would need more than
/// min(kMaxSubsteps, kMaxSubsampled / npts) sub-steps per sample (at T = dt/10, twenty times the record's
/// Nyquist frequency, the oscillator is rigid and SA = PGA); above `max` = 2e4 dt the Nigam-Jennings
/// coefficients lose their digits to cancellation (their relative error grows as (w dt)^-3: 3e-7 at
/// T = 2e4 dt, 1e-5 at 1e5 dt, 100 % at 6e6 dt, checked against 60-digit arithmetic).
struct PeriodRange {
  double min = 0.0, max = 0.0;
  int max_substeps = 1;
};
PeriodRange period_range(const TimeSeries& accel);

struct SpectrumOptions {
  std::vector<double> periods;                                    ///< s, > 0
  std::vector<double> dampings{0.05};                             ///< fractions of critical, in [0, 1)
  ShortPeriodMode short_period = ShortPeriodMode::LinearSubstep;  ///< PEER-compatible default
  SpectrumMethod method = SpectrumMethod::NigamJennings;
  /// The options alone: positive finite periods, dampings in [0, 1), the count limits.
  void validate() const;
  /// validate() and the limits of this record: every period inside period_range(accel), and for the fft
  /// method a zero-padded length within kMaxSubsampled. `what` starts the message ("--periods 1e-6").
  void validate(const TimeSeries& accel, const std::string& what = "spectrum") const;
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
/// band-limited (FFT) upsampled by ns first. Fft method: docs/spectra.md §1.5, zero-padded by
/// ln(100)/(zeta w) seconds (needs zeta > 0), evaluated serially (a cross-check, not the fast path).
std::vector<SpectrumPoint> response_spectrum(const TimeSeries& accel, const SpectrumOptions& options);

/// "none" | "linear-substep" | "fft-resample";  "nj" | "fft". Parsers throw InputError on other names.
std::string to_string(ShortPeriodMode m);
std::string to_string(SpectrumMethod m);
ShortPeriodMode parse_short_period_mode(const std::string& name);
SpectrumMethod parse_spectrum_method(const std::string& name);

/// Boore's number of sub-steps for period T at sample interval dt (docs/spectra.md §1.6); saturates at
/// INT_MAX for periods so short that the count would not fit (validate() rejects those).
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
