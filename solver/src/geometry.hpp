#pragma once
// Particle placement (solver.md section 2): one lattice of spacing dx for the liquid, boundary particles
// outside the inner surface in n_layers layers; cylinder walls on smooth rings, and by default the cylinder's
// liquid on rings too (a Cartesian disc cannot conform to them). The inner surface lies half way between the
// outermost liquid layer and the innermost boundary layer.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "slosh/solver/simulation.hpp"

namespace slosh::solver::detail {

/// Boundary particle kinds (for the force probes).
enum BoundaryType : std::uint8_t { kBottom = 0, kWall = 1, kRoof = 2 };

/// The tank as the particles represent it (box sides rounded to whole multiples of dx).
struct TankModel {
  bool box = true;
  double half_x = 1.5, half_y = 1.5;  ///< box: inner half sizes, m (cylinder: radius)
  double radius = 0.0;
  double height = 3.0;                            ///< inner roof height, m (multiple of dx)
  double depth = 2.0;                             ///< still-water depth, m (multiple of dx)
  int nx = 0, ny = 0, nz_fluid = 0, nz_tank = 0;  ///< lattice counts inside
  double dx = 0.05;
  double probe_x = 1.4;  ///< |x| of the wall probe lines (one h inside the inner surface)
};

TankModel tank_model(const SimulationConfig& c);

/// First zero of J1' (lambda_1 = 1.8411837813...), by bisection on J1'(x) = J0(x) - J1(x)/x.
double bessel_j1_prime_zero();

/// Initial first-mode surface elevation at plan position (x, y) for wall amplitude A (solver.md / issue 4).
double initial_eta(const TankModel& m, double amplitude, double x, double y);

/// Calls fluid(pos) for each liquid particle and boundary(pos, type) for each boundary particle, in a fixed
/// order. pos is {x, z} in 2D and {x, y, z} in 3D. With an initial tilt the liquid keeps the unstretched
/// lattice points below the tilted surface z < D + eta(x, y): stretching the columns instead would give every
/// column the same mass, i.e. a hydrostatically level liquid whose tilt is only a density error.
template <int D, class Fluid, class Boundary>
void place_particles(const SimulationConfig& c, const TankModel& m, Fluid&& fluid, Boundary&& boundary) {
  const double dx = m.dx;
  const int nl = c.boundary_layers;
  auto zc = [&](int k) { return (k + 0.5) * dx; };
  // A lattice point belongs to the liquid when its centre lies below the (tilted) surface; without a tilt
  // this is k < nz_fluid exactly (the centre is half a spacing from the surface).
  auto wet = [&](double x, double y, int k) {
    return k >= 0 && zc(k) < m.depth + initial_eta(m, c.initial_tilt, x, y);
  };
  if constexpr (D == 2) {
    for (int k = -nl; k < m.nz_tank + nl; ++k)
      for (int i = -nl; i < m.nx + nl; ++i) {
        const double x = (i + 0.5) * dx - m.half_x;
        const bool inside_x = i >= 0 && i < m.nx;
        if (inside_x && k >= 0 && k < m.nz_tank) {
          if (wet(x, 0.0, k)) fluid(std::array<double, 2>{x, zc(k)});
          continue;
        }
        const std::uint8_t type = k < 0 ? kBottom : (k >= m.nz_tank ? kRoof : kWall);
        boundary(std::array<double, 2>{x, zc(k)}, type);
      }
  } else if (m.box) {
    for (int k = -nl; k < m.nz_tank + nl; ++k)
      for (int j = -nl; j < m.ny + nl; ++j)
        for (int i = -nl; i < m.nx + nl; ++i) {
          const double x = (i + 0.5) * dx - m.half_x, y = (j + 0.5) * dx - m.half_y;
          const bool inside = i >= 0 && i < m.nx && j >= 0 && j < m.ny;
          if (inside && k >= 0 && k < m.nz_tank) {
            if (wet(x, y, k)) fluid(std::array<double, 3>{x, y, zc(k)});
            continue;
          }
          const std::uint8_t type = k < 0 ? kBottom : (k >= m.nz_tank ? kRoof : kWall);
          boundary(std::array<double, 3>{x, y, zc(k)}, type);
        }
  } else {
    // Cylinder: bottom and roof discs on the lattice out to R + n_layers dx; walls on rings at
    // R + (layer + 1/2) dx; the liquid on rings at (q + 1/2) R/n, n = round(R/dx), the outermost dx/2 inside
    // the wall at every angle (conforming), or on the lattice points with r <= R - dx/2 (the paper's
    // Cartesian arrangement, 1-2 dx gaps against the rings).
    const double R = m.radius;
    const int n = static_cast<int>(std::ceil((R + nl * dx) / dx)) + 1;
    const double r_liquid = R - 0.5 * dx, r_disc = R + nl * dx;
    const bool rings = c.cylinder_liquid == "rings";
    const int n_rings = static_cast<int>(std::lround(R / dx));
    // Rings of one layer at radii rr, about dx apart; alternate rings rotated by half a spacing.
    auto ring = [&](double rr, int parity, auto&& emit) {
      const int count = std::max(1, static_cast<int>(std::lround(2.0 * kPi * rr / dx)));
      for (int q = 0; q < count; ++q) {
        const double th = 2.0 * kPi * (q + 0.5 * parity) / count;
        emit(rr * std::cos(th), rr * std::sin(th));
      }
    };
    for (int k = -nl; k < m.nz_tank + nl; ++k) {
      const bool disc = k < 0 || k >= m.nz_tank;
      for (int j = -n; j < n; ++j)
        for (int i = -n; i < n; ++i) {
          const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, r = std::hypot(x, y);
          if (disc && r <= r_disc)
            boundary(std::array<double, 3>{x, y, zc(k)}, k < 0 ? kBottom : kRoof);
          else if (!disc && !rings && r <= r_liquid && wet(x, y, k))
            fluid(std::array<double, 3>{x, y, zc(k)});
        }
      if (disc) continue;
      if (rings)
        for (int q = 0; q < n_rings; ++q)
          ring((q + 0.5) * R / n_rings, q % 2, [&](double x, double y) {
            if (wet(x, y, k)) fluid(std::array<double, 3>{x, y, zc(k)});
          });
      for (int layer = 0; layer < nl; ++layer)
        ring(R + (layer + 0.5) * dx, (rings ? n_rings + layer : layer) % 2, [&](double x, double y) {
          boundary(std::array<double, 3>{x, y, zc(k)}, kWall);
        });
    }
  }
}

}  // namespace slosh::solver::detail
