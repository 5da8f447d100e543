#pragma once
// Private helpers of the verification harness: signal analysis (correlation, free-decay period and
// logarithmic decrement, power-law fits), SPH configuration as JSON (for task hashing), small utilities.
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../report_util.hpp"
#include "slosh/pipeline/verify.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::pipeline::verify {

inline nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

/// Glob match with * and ? (whole string).
bool glob_match(const std::string& pattern, const std::string& text);

/// Every field of the config that changes a run's result (for the DAG's input hash and the report).
nlohmann::json sim_config_json(const solver::SimulationConfig& c);

/// Pearson correlation coefficient of two equally long series (NaN if either is constant).
using detail::pearson;  // pipeline/src/report_util.hpp

double max_abs(const std::vector<double>& v);

/// Linear interpolation of (t, y) at the times `at` (clamped to the ends).
std::vector<double> interp(const std::vector<double>& t, const std::vector<double>& y,
                           const std::vector<double>& at);

/// The values y[i] of the samples with t0 <= t[i] <= t1.
std::vector<double> slice(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1);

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

/// y = C x^p by least squares on (log x, log y); points with y <= 0 are left out.
struct PowerFit {
  double order = kNaN, coefficient = kNaN;
  std::size_t points = 0;
};
PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y);

/// Half the difference of the two wall probes: the antisymmetric (odd-mode) part of the wall elevation,
/// insensitive to a common offset of the detected free surface.
std::vector<double> antisymmetric(const Probes& p);

/// Free decay of a released first-mode tilt: fit_free_decay on the antisymmetric wall elevation for
/// t >= T1/2. Not detrended: the antisymmetric part already cancels the probes' common still-level offset,
/// and a one-period moving average of an oscillation damped at zeta ~ 0.1 is not zero, so subtracting it
/// shifts the crossings (measured on the 2D L/dx = 60 run: period -3.8 % detrended, -1.6 % as is). The first
/// half period is the release of a staircase tilt, not a clean mode.
DecayFit fit_released_tilt(const Probes& p, double T1, double hysteresis = 0.1);

/// The n-th zero of J1'(x) by bisection (std::cyl_bessel_j; independent of analytic/'s GSL root finder).
double j1p_zero(int n);

/// "0.05" -> "0p05" (for ids).
std::string id_number(double v);

}  // namespace slosh::pipeline::verify
