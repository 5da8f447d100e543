#pragma once
// The solver's probes.csv and health.csv read back by column name (the columns are documented with
// run_simulation in solver/include/slosh/solver/simulation.hpp), and the free-decay measurement on them.
#include <filesystem>
#include <vector>

#include "slosh/pipeline/analysis.hpp"

namespace slosh::pipeline::analysis {

struct Probes {
  std::vector<double> t, ag, eta_pos, eta_neg, ke, roof, shear, moment, mass, dt;
  /// The outer lines (h further in), the extrapolation to the wall, and the per-interval force peaks and
  /// impulses.
  std::vector<double> eta_pos_outer, eta_neg_outer, eta_wall_pos, eta_wall_neg;
  std::vector<double> roof_peak, roof_impulse, shear_peak, shear_impulse;
  double probe_x = kNaN;  ///< |x| of the wall probe lines (from the header), m
};
struct Health {
  std::vector<double> t, outside, max_speed, rho_min, rho_max, max_disp, bottom_force;
};
/// IoError naming the file when a column is missing or a cell is not a number.
Probes read_probes(const std::filesystem::path& csv);
Health read_health(const std::filesystem::path& csv);

/// Half the difference of the two wall probes: the antisymmetric (odd-mode) part of the wall elevation,
/// insensitive to a common offset of the detected free surface.
std::vector<double> antisymmetric(const Probes& p);

/// Free decay of a released first-mode tilt: fit_free_decay on the antisymmetric wall elevation for
/// t >= T1/2. Not detrended: the antisymmetric part already cancels the probes' common still-level offset,
/// and a one-period moving average of an oscillation damped at zeta ~ 0.1 is not zero, so subtracting it
/// shifts the crossings (measured on the 2D L/dx = 60 run: period -3.8 % detrended, -1.6 % as is). The first
/// half period is the release of a staircase tilt, not a clean mode.
DecayFit fit_released_tilt(const Probes& p, double T1, double hysteresis = 0.1);

/// The probes of a free decay from time t0 on: time, base shear, antisymmetric wall elevation, kinetic
/// energy (a column the Probes do not hold, of another length than t, stays empty).
struct DecayWindow {
  std::vector<double> t, shear, eta, ke;
};
DecayWindow decay_window(const Probes& p, double t0);

/// Three estimates of the damping of one free decay that do not depend on the zero crossings of one probe:
/// damped-sinusoid fits (fit_damped_sinusoid) to the base shear and to the antisymmetric wall elevation, and
/// the decay of the kinetic energy's half-period peaks (fit_energy_decay), all over t >= t0; started from
/// `period` and `damping`.
struct DampingEstimates {
  SinusoidFit shear, eta;
  EnergyDecay energy;
};
DampingEstimates estimate_damping(const Probes& p, double t0, double period, double damping);

}  // namespace slosh::pipeline::analysis
