// Tank model and particle counts (solver.md section 2).
#include "geometry.hpp"

#include <cmath>

namespace slosh::solver::detail {

TankModel tank_model(const SimulationConfig& c) {
  TankModel m;
  m.dx = c.dx;
  m.box = c.tank.is_box();
  m.nz_tank = static_cast<int>(std::lround(c.tank.height / c.dx));
  m.nz_fluid = static_cast<int>(std::lround(c.fill / c.dx));
  m.height = m.nz_tank * c.dx;
  m.depth = m.nz_fluid * c.dx;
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
  m.probe_x = m.half_x - (c.probe_inset > 0.0 ? c.probe_inset : h);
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
