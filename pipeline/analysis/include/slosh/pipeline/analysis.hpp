#pragma once
// slosh::pipeline_analysis: the small numerical jobs the study, the verification catalogue and the tests
// share (one copy each): CSV columns by name, interpolation, correlation, line, power-law and free-decay
// fits, glob matching. Depends on common and GSL only, so any pipeline part and any test may use it.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace slosh::pipeline::analysis {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// v as a JSON number, or null when it is NaN or infinite (JSON has neither).
inline nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

/// A numeric CSV with '#' comment lines and one header row; columns by name.
struct Csv {
  std::filesystem::path path;  ///< where it was read from (for error messages)
  std::vector<std::string> header;
  std::vector<std::string> comments;  ///< the '#' lines, in order
  std::vector<std::vector<double>> cols;
  /// The column named `name`; IoError naming the file when there is none.
  const std::vector<double>& col(const std::string& name) const;
  bool has(const std::string& name) const;
  std::size_t rows() const { return cols.empty() ? 0 : cols[0].size(); }
};
/// IoError naming the file and line on a row whose cell count differs from the header's or on a cell that
/// is not a number, and on a file with no header row.
Csv read_csv(const std::filesystem::path& path);

/// y sampled at the times `at` by linear interpolation of (t, y), clamped to the end values outside
/// [t.front(), t.back()]; `t` ascending. With no samples every value is NaN (nothing to interpolate).
std::vector<double> interp(const std::vector<double>& t, const std::vector<double>& y,
                           const std::vector<double>& at);

/// The values y[i] of the samples with t0 <= t[i] <= t1.
std::vector<double> slice(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1);

double max_abs(const std::vector<double>& v);

/// Largest sum of `v` over any `k` >= 1 consecutive samples, 0 when none is positive (the impulse of one
/// impact from per-interval impulses).
double max_window_sum(const std::vector<double>& v, std::size_t k);

/// The duration of "one impact" on the roof, s: Table 3's largest roof impulse and the verify roof case
/// sum the impulse over any window this long (docs/solver.md section 3).
inline constexpr double kImpactWindow = 0.05;

/// The whole number of intervals of `dt` nearest to `window`, at least 1 (an impact window in output
/// intervals).
std::size_t whole_intervals(double window, double dt);

/// Pearson correlation coefficient of the first min(|a|, |b|) samples (gsl_stats_correlation); NaN when
/// undefined (fewer than 2 samples or a constant series).
double pearson(const std::vector<double>& a, const std::vector<double>& b);

/// Least-squares line y = intercept + slope x (gsl_fit_linear); NaN when x is constant or n < 2.
struct LineFit {
  double slope = kNaN, intercept = kNaN;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// y = C x^p by least squares on (log x, log y); points with x <= 0 or y <= 0 are left out.
struct PowerFit {
  double order = kNaN, coefficient = kNaN;
  std::size_t points = 0;
};
PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

/// Free-decay analysis of a signal oscillating about zero.
struct DecayFit {
  double period = kNaN;           ///< damped period from a least-squares line through the zero crossings, s
  double damping = kNaN;          ///< fraction of critical, from the log decrement of the half-cycle peaks
  std::vector<double> crossings;  ///< zero-crossing times, s
  std::vector<double> peak_t, peak_a;  ///< time and |value| of the peak of each full half cycle
};
/// Zero crossings use hysteresis (the signal must reach +-hysteresis * max|y| on each side), so noise
/// near zero does not add crossings. Peaks are refined by a parabola through the three samples around
/// each maximum of |y|. Damping: ln|peak| = c - sigma t fitted by least squares; with the measured damped
/// frequency w_d = 2 pi / period, zeta = sigma / sqrt(sigma^2 + w_d^2) (exact for a damped linear
/// oscillator, y = A exp(-zeta w t) cos(w_d t)).
DecayFit fit_free_decay(const std::vector<double>& t, const std::vector<double>& y, double hysteresis = 0.1);

/// Least-squares damped sinusoid y = exp(-sigma tau) (a cos w tau + b sin w tau) + c, tau = t - t.front()
/// (GSL gsl_multifit_nlinear, trust region, analytic Jacobian), started from `period` and `damping` with a,
/// b, c by linear least squares. period = 2 pi / w, damping zeta = sigma / sqrt(sigma^2 + w^2) (exact for a
/// damped linear oscillator); standard errors from the covariance scaled by the residual variance.
struct SinusoidFit {
  double period = kNaN, damping = kNaN, amplitude = kNaN, offset = kNaN;
  double period_se = kNaN, damping_se = kNaN;
  double rms_residual = kNaN;  ///< rms of the residual over max|y|
  std::size_t iterations = 0;
  bool converged = false;
};
SinusoidFit fit_damped_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double period,
                                double damping);

/// Damping from the sloshing energy: the kinetic energy peaks once per half period (as the surface passes
/// level, where a linear standing wave's energy is all kinetic) and decays as exp(-2 sigma t); ln(peak)
/// fitted by least squares, zeta = sigma / sqrt(sigma^2 + (2 pi / period)^2).
struct EnergyDecay {
  double damping = kNaN;
  std::size_t peaks = 0;
};
EnergyDecay fit_energy_decay(const std::vector<double>& t, const std::vector<double>& e, double period);

/// Glob match of the whole text with * (any run) and ? (any one character).
bool glob_match(const std::string& pattern, const std::string& text);
/// How --only selects ids: a glob when the pattern has * or ?, else a substring ("kobe" selects every
/// id containing it).
bool id_matches(const std::string& pattern, const std::string& id);

}  // namespace slosh::pipeline::analysis
