#pragma once
// Record processing (docs/spectra.md "What this component does", 2): unit conversion, baseline removal,
// Butterworth filtering, scaling to a target PGA, linear resampling. All operate on TimeSeries whose
// `units` is "g", "m/s2" or "cm/s2".
#include <string>

#include "slosh/common/time_series.hpp"
#include "slosh/common/units.hpp"

namespace slosh::spectra {

/// Rescales the values into `to` and sets ts.units.
void convert_units(TimeSeries& ts, AccelUnit to);

enum class Baseline { None, Mean, Linear };
/// "none" | "mean" | "linear".
Baseline parse_baseline(const std::string& name);
/// Subtracts the mean, or the least-squares straight line a + b t, of the acceleration.
void remove_baseline(TimeSeries& ts, Baseline b);

/// Butterworth filter, bilinear transform with pre-warped corners, cascaded second-order sections.
/// f_low > 0 adds a high-pass at f_low, f_high > 0 a low-pass at f_high (both: band-pass).
/// Causal: |H|^2 = 1/(1 + (tan(pi f dt)/tan(pi fc dt))^(2 order)) per low-pass (high-pass: ratio inverted).
/// zero_phase runs the cascade forward then backward (magnitude squared, no phase shift; no padding).
struct ButterworthOptions {
  int order = 4;
  double f_low = 0.0;   ///< Hz, 0 = no high-pass
  double f_high = 0.0;  ///< Hz, 0 = no low-pass
  bool zero_phase = true;
  void validate(double dt) const;  ///< order 1..12, 0 < f_low < f_high < Nyquist where given
};
void butterworth(TimeSeries& ts, const ButterworthOptions& options);
/// The analytic magnitude |H(f)| of butterworth() (single pass; zero-phase applies it twice).
double butterworth_gain(const ButterworthOptions& options, double dt, double f);

/// Multiplies by target/PGA (target in the series' units); returns the factor. Throws on a zero record.
double scale_to_pga(TimeSeries& ts, double target_pga);

/// Linear interpolation onto a new sample interval (same start and duration, last sample <= duration).
TimeSeries resample_linear(const TimeSeries& ts, double new_dt);

}  // namespace slosh::spectra
