// Tank model and particle counts (docs/solver.md section 2).
#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace slosh::solver::detail {

TankModel tank_model(const SimulationConfig& c) {
  TankModel m;
  m.dx = c.dx;
  m.box = c.tank.is_box();
  const double H = c.tank.height, D = c.fill;
  m.nz_fluid = std::max(1, static_cast<int>(std::lround(D / c.dx)));
  const int nz_air = std::max(1, static_cast<int>(std::lround((H - D) / c.dx)));
  m.nz_tank = m.nz_fluid + nz_air;
  m.dz = D / m.nz_fluid;
  m.dz_air = (H - D) / nz_air;
  // Whole multiples of dx keep the one lattice (k + 1/2) dx, bitwise as before the exact depth.
  m.uniform = std::abs(m.dz - c.dx) <= 1e-9 * c.dx && std::abs(m.dz_air - c.dx) <= 1e-9 * c.dx;
  if (m.uniform) m.dz = m.dz_air = c.dx;
  m.depth = m.uniform ? m.nz_fluid * c.dx : D;
  m.height = m.uniform ? m.nz_tank * c.dx : H;
  m.pressure_points = static_cast<int>(std::lround(H / c.dx));
  const double h = c.smoothing_length();
  if (m.box) {
    m.nx = static_cast<int>(std::lround(c.tank.length / c.dx));
    m.ny = static_cast<int>(std::lround(c.tank.width / c.dx));
    m.half_x = 0.5 * m.nx * c.dx;
    m.half_y = 0.5 * m.ny * c.dx;
  } else {
    m.radius = c.tank.radius;
    m.half_x = m.half_y = m.radius;
  }
  m.cell_area = std::pow(c.dx, c.dim - 1);
  if (!m.box && c.cylinder_liquid == "rings") {
    const int n = ring_count(m.radius, c.dx);
    long per_layer = 0;
    for (int q = 0; q < n; ++q) per_layer += ring_particles((q + 0.5) * m.radius / n, c.dx);
    m.cell_area = kPi * m.radius * m.radius / static_cast<double>(per_layer);
  }
  m.probe_x = m.half_x - c.probe_distance();
  m.probe_x_outer = m.probe_x - h;
  m.pressure_x = m.half_x - h;
  return m;
}

double bessel_j1_prime_zero() {
  auto d = [](double x) { return std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x; };
  double lo = 1.5, hi = 2.2;  // J1' changes sign once in this bracket
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((d(lo) > 0.0) == (d(mid) > 0.0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

double initial_eta(const TankModel& m, double amplitude, double x, double y) {
  if (amplitude == 0.0) return 0.0;
  if (m.box) return amplitude * std::sin(kPi * x / (2.0 * m.half_x));
  // A J1(lambda1 r/R)/J1(lambda1) cos(theta), and r cos(theta) = x.
  const double lam = bessel_j1_prime_zero();
  const double r = std::hypot(x, y);
  if (r < 1e-12) return 0.0;
  const double cos_t = x / r;
  return amplitude * std::cyl_bessel_j(1.0, lam * r / m.radius) / std::cyl_bessel_j(1.0, lam) * cos_t;
}

}  // namespace slosh::solver::detail
