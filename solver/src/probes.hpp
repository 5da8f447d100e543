#pragma once
// Probes of docs/solver.md section 3: wall elevation, kinetic energy, roof force, base shear and moment, wall
// pressure profiles and health figures, measured from the current state.
#include <cstddef>
#include <vector>

#include "sph.hpp"

namespace slosh::solver::detail {

/// One row of probes.csv. eta_*: at the two elevation lines and extrapolated to the wall; roof and shear:
/// the sample at t; *_peak and *_impulse over the output interval ending at t (from every time step).
struct ProbeRow {
  double t = 0, ag = 0, eta_pos = 0, eta_neg = 0, ke = 0, roof = 0, shear = 0, moment = 0, mass = 0, dt = 0;
  double eta_pos_outer = 0, eta_neg_outer = 0, eta_wall_pos = 0, eta_wall_neg = 0;
  double roof_peak = 0, roof_impulse = 0, shear_peak = 0, shear_impulse = 0;
};

struct HealthRow {
  std::size_t outside = 0;  ///< liquid particles beyond the tank's inner surface
  double max_speed = 0, rho_min = 0, rho_max = 0, max_disp = -1, bottom_force = 0, thermal = 0;
};

/// Wall pressure on the two pressure lines (x = +/- pressure_x, y = 0), every dx in height.
struct Profile {
  std::vector<double> z, p_pos, p_neg, frac_pos, frac_neg;
};

/// Brings the grid and the equation of state up to date (as the next step would: the trajectory does not
/// change), then measures everything at s.t but the force windows' peaks and impulses (RunFiles adds them).
template <int D>
ProbeRow measure(Sim<D>& s, double ag, HealthRow& health);

/// Wall pressure profiles (call after measure(), which updates the equation of state).
template <int D>
Profile wall_pressure(const Sim<D>& s);

/// Free-surface height on the vertical line at plan position x (y = 0): the highest z where the liquid
/// fraction sum (m/rho) W reaches 0.5 (linear between samples dx/4 apart); returns z, m.
template <int D>
double free_surface(const Sim<D>& s, double x);

}  // namespace slosh::solver::detail
