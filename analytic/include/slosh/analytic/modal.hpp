#pragma once
// Exact linear potential-flow sloshing of a rigid tank under horizontal base acceleration a_g(t)
// along x (docs/analytic.md §2): natural modes, the modal (Veletsos 1984) time history, free-surface
// elevation, wall/base pressures, base shear and overturning moment. Public API used by the
// pipeline, the verification harness and the solver tests: keep stable.
//
// Conventions (docs/analytic.md §2.1):
//  * modal oscillator  D'' + 2 zeta w D' + w^2 D = -a_g(t), from rest; A_n = w_n^2 D_n (m/s^2);
//  * x from the tank centre (box: x in [-L/2, L/2]; cylinder: x = r cos(theta)), z up from the base;
//  * eta(x) = sum_n c_n phi_n(x) A_n / g, so a tank accelerating towards +x first lowers the +x wall;
//    the quasi-static limit is eta = -x a_g / g (the liquid tilts against the acceleration);
//  * base shear Q = force of the tank on the liquid along +x = m_i a_g - sum m_cn A_n (this sign
//    follows from integrating the §2.2/§2.3 pressures; docs/analytic.md writes "+" as a magnitude
//    convention; the quasi-static limit is Q = m a_g). Moments M = m_i h_i a_g - sum m_cn h_cn A_n
//    about the base line through the tank centre (EBP: walls only; IBP: walls + base).
// All quantities SI (m, s, kg, N, N m, Pa).
#include <string>
#include <vector>

#include "slosh/common/tank.hpp"
#include "slosh/common/time_series.hpp"

namespace slosh::analytic {

/// First n zeros of J1'(x) (x > 0), found by bracketing and Brent's method on J1' = J0 - J1/x (GSL),
/// absolute tolerance 1e-13. 1.841183781, 5.331442774, 8.536316366, ...
std::vector<double> j1prime_zeros(int n);

/// One natural sloshing mode of the tank at liquid depth H.
struct SloshingMode {
  int n = 1;            ///< box: k_n = n pi / L (n = 1, 2, ...); cylinder: n-th zero of J1'
  bool excited = true;  ///< excited by x motion (box: odd n; cylinder: every n of the cos(theta) family)
  double k = 0.0;       ///< wavenumber, 1/m (box n pi/L; cylinder lambda_n / R)
  double omega = 0.0;   ///< rad/s:  w^2 = g k tanh(k H)
  double period = 0.0;  ///< s
  /// Wall coefficient: eta(wall, +x) = half_extent_x * wall_coefficient * A_n / g.
  /// Box 8/(n^2 pi^2) (odd n), cylinder 2/(lambda_n^2 - 1); 0 for unexcited modes. Sum over modes = 1.
  double wall_coefficient = 0.0;
  double mass_ratio = 0.0;        ///< m_cn / m (0 for unexcited)
  double height_ebp_ratio = 0.0;  ///< h_cn / H, excluding base pressure
  double height_ibp_ratio = 0.0;  ///< h'_cn / H, including base pressure
};

/// The first n_modes EXCITED modes (what the time history and the design values use). For the box
/// these are n = 1, 3, 5, ...; for the cylinder n = 1, 2, 3, ... Throws InputError for n_modes < 1 or a bad
/// fill.
std::vector<SloshingMode> sloshing_modes(const Tank& tank, double depth, int n_modes);

/// Every natural mode up to index n_modes (box: n = 1..n_modes including the unexcited even ones,
/// flagged excited = false; cylinder: same as sloshing_modes). Used by `slosh periods`.
std::vector<SloshingMode> natural_modes(const Tank& tank, double depth, int n_modes);

/// Exact rigid (impulsive) part, docs/analytic.md §2.2 / §2.3, series summed with an integral tail
/// correction (relative error < 1e-10).
struct ImpulsiveProperties {
  double mass_ratio = 0.0;        ///< m_i / m
  double height_ebp_ratio = 0.0;  ///< h_i / H
  double height_ibp_ratio = 0.0;  ///< h'_i / H
};
ImpulsiveProperties impulsive_properties(const Tank& tank, double depth);

/// Options of the modal time history. Per-mode damping overrides `damping` where given.
struct ModalOptions {
  int modes = 8;                     ///< number of excited convective modes
  double damping = 0.005;            ///< fraction of critical, every mode (EN 1998-4 / ACI: 0.5 %)
  std::vector<double> mode_damping;  ///< optional per-mode damping (size <= modes), fractions
  double density = 1000.0;           ///< liquid density, kg/m^3
  void validate() const;             ///< throws InputError naming the bad option
  double damping_of(int i) const {
    return i < static_cast<int>(mode_damping.size()) ? mode_damping[i] : damping;
  }
};

/// Time history on the record's own samples (t = t0 + i dt).
struct ModalResponse {
  std::vector<double> t, ag;  ///< s, m/s^2
  std::vector<double> eta_pos,
      eta_neg;                     ///< free-surface elevation at x = +half_extent and -half_extent (y = 0), m
  std::vector<double> base_shear;  ///< Q(t), N
  std::vector<double> moment_ebp;  ///< M(t) excluding base pressure, N m
  std::vector<double> moment_ibp;  ///< M(t) including base pressure, N m
  std::vector<std::vector<double>> A;  ///< pseudo-acceleration A_n(t) = w_n^2 D_n of each mode, m/s^2
  std::vector<SloshingMode> modes;     ///< the modes used
  ImpulsiveProperties impulsive;
  double liquid_mass = 0.0;  ///< kg
  /// Truncation error: remainder of the wall-coefficient series, 1 - sum_{n<=N} wall_coefficient
  /// (the fraction of the quasi-static wall elevation the omitted modes carry).
  double truncation_error = 0.0;
  /// Mass-series remainder 1 - m_i/m - sum_{n<=N} m_cn/m (convective mass omitted from Q and M).
  double mass_truncation = 0.0;
  /// max|eta_pos| with 2N modes minus with N modes, m (a direct estimate of the truncation effect).
  double eta_peak_change_2n = 0.0;
};

/// The modal (Veletsos 1984) time history for ground acceleration ag (values in m/s^2, uniform dt).
ModalResponse modal_time_history(const Tank& tank, double depth, const TimeSeries& ag,
                                 const ModalOptions& options);

/// Free-surface elevation eta(t) (m) at plan point (x, y) (box: |x| <= L/2; cylinder: x^2 + y^2 <= R^2),
/// on the record's samples. The pipeline evaluates it at the SPH probe position.
std::vector<double> wall_elevation(const Tank& tank, double depth, const TimeSeries& ag,
                                   const ModalOptions& options, double x, double y);

/// Dynamic pressure (Pa) at point (x, y, z) inside the liquid (a wall or base point, or any interior
/// point): impulsive (rigid, docs/analytic.md §2.2/§2.3, series of `impulsive_terms` terms) and
/// convective (modal) parts; total = impulsive + convective. Hydrostatic pressure not included.
struct PressureHistory {
  std::vector<double> impulsive, convective;
};
PressureHistory pressure_history(const Tank& tank, double depth, const TimeSeries& ag,
                                 const ModalOptions& options, double x, double y, double z,
                                 int impulsive_terms = 200);

/// Spatial shape of the rigid (impulsive) pressure: p_i(x,y,z,t) = -rho a_g(t) *
/// impulsive_pressure_shape(...), m. Box: H sum 2(-1)^m/nu^2 sinh(nu x/H)/cosh(nu L/2H) cos(nu z/H);
/// cylinder: C_i(xi, zeta) H cos(theta).
double impulsive_pressure_shape(const Tank& tank, double depth, double x, double y, double z,
                                int terms = 200);

/// Spatial shape of mode `mode` at the free surface: eta = shape * A_n / g (m per unit A_n/g).
double surface_shape(const Tank& tank, const SloshingMode& mode, double x, double y);

}  // namespace slosh::analytic
