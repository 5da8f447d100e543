#pragma once
// Particle placement (docs/solver.md section 2): a lattice of horizontal spacing dx for the liquid (its
// vertical spacing set so that the still-water depth is exact, TankModel), boundary particles outside the
// inner surface in n_layers layers; cylinder walls on smooth rings, and by default the cylinder's liquid on
// rings too (a Cartesian disc cannot conform to them). Each particle sits at the centre of the cell it stands
// for, so the inner surface lies half way between the outermost liquid layer and the innermost boundary
// layer.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "slosh/solver/simulation.hpp"

namespace slosh::solver::detail {

/// Boundary particle kinds (for the force probes).
enum BoundaryType : std::uint8_t { kBottom = 0, kWall = 1, kRoof = 2 };

/// The tank as the particles represent it. Horizontally the box sides are rounded to whole multiples of dx;
/// vertically the still-water depth D and the roof height H are exact (docs/solver.md section 2: at the 95 %
/// fill the freeboard is the quantity under study): the liquid and the bottom layers are cells of dz = D /
/// round(D/dx), the interior above the liquid cells of dz_air = (H - D) / round((H - D)/dx), the roof layers
/// cells of dx. Where D and H are whole multiples of dx this is the one lattice of spacing dx.
struct TankModel {
  bool box = true;
  double half_x = 1.5, half_y = 1.5;  ///< box: inner half sizes, m (cylinder: radius)
  double radius = 0.0;
  double height = 3.0;  ///< inner roof height, m
  double depth = 2.0;   ///< still-water depth, m
  int nx = 0, ny = 0;   ///< lattice columns inside (box)
  int nz_fluid = 0;     ///< liquid layers (cells of dz)
  int nz_tank = 0;      ///< interior layers below the roof: nz_fluid + the air layers (cells of dz_air)
  double dx = 0.05;
  double dz = 0.05, dz_air = 0.05;  ///< vertical spacings of the liquid and of the interior above it, m
  bool uniform = true;              ///< dz == dz_air == dx
  /// Plan area of a liquid particle's cell, m^2 (m in 2D): dx^(d-1) on the lattice; pi R^2 / (particles per
  /// layer) for the cylinder's rings, whose integer counts make the cells differ from dx^2 by up to 3 % at
  /// coarse dx (the paper's Cartesian disc keeps dx^2, with its volume deficit against the wall).
  double cell_area = 0.0025;
  double probe_x = 1.4;        ///< |x| of the wall elevation lines (probe_inset inside; default 2h)
  double probe_x_outer = 1.3;  ///< |x| of the second elevation line, h further in (wall extrapolation)
  double pressure_x = 1.45;    ///< |x| of the wall pressure lines (one h inside, docs/solver.md section 3)
  int pressure_points = 60;    ///< wall pressure samples every dx from dx/2 up to the roof

  /// Height of the centre of layer k (k < 0: bottom layers, k >= nz_tank: roof layers), m.
  double layer_z(int k) const {
    if (uniform) return (k + 0.5) * dx;
    if (k < nz_fluid) return (k + 0.5) * dz;
    if (k < nz_tank) return depth + (k - nz_fluid + 0.5) * dz_air;
    return height + (k - nz_tank + 0.5) * dx;
  }
  /// Volume a liquid particle stands for, cell_area dz, m^3 (m^2 in 2D): N of them hold the inner volume
  /// below the still surface.
  double particle_volume() const { return cell_area * dz; }
  /// The elevation at the wall `side` (+1: x > 0, -1: x < 0) from its two lines, m. In the tank frame
  /// (linear theory, docs/solver.md §3) eta = -(a_g / g) x + eta_c: the tilt of the body force
  /// (-a_g, -g) plus sloshing modes, whose slope vanishes at a vertical wall (no flux: the modes are even in
  /// the distance s from the wall, eta_c = eta_w + c s^2 + O(s^4)). The tilt is removed with the ground
  /// acceleration of the sample (`tilt` = a_g / g), the remainder fitted through the two lines, the tilt
  /// at the wall added back. Exact for the tilt and for a quadratic; tilt 0 gives (9 eta1 - 4 eta2) / 5.
  double wall_extrapolation(double eta_inner, double eta_outer, double tilt, int side) const {
    const double s1 = half_x - probe_x, s2 = half_x - probe_x_outer;
    const double r1 = eta_inner + tilt * side * probe_x, r2 = eta_outer + tilt * side * probe_x_outer;
    return (r1 * s2 * s2 - r2 * s1 * s1) / (s2 * s2 - s1 * s1) - tilt * side * half_x;
  }
};

TankModel tank_model(const SimulationConfig& c);

/// Liquid rings of the cylinder: n = round(R/dx) rings at radii (q + 1/2) R/n, each of round(2 pi r / dx)
/// particles (at least one).
inline int ring_count(double R, double dx) { return static_cast<int>(std::lround(R / dx)); }
inline int ring_particles(double r, double dx) {
  return std::max(1, static_cast<int>(std::lround(2.0 * kPi * r / dx)));
}

/// First zero of J1' (lambda_1 = 1.8411837813...), by bisection on J1'(x) = J0(x) - J1(x)/x.
double bessel_j1_prime_zero();

/// Initial first-mode surface elevation at plan position (x, y) for wall amplitude A (docs/solver.md §6 test
/// 4).
double initial_eta(const TankModel& m, double amplitude, double x, double y);

/// Calls fluid(pos) for each liquid particle and boundary(pos, type) for each boundary particle, in a fixed
/// order. pos is {x, z} in 2D and {x, y, z} in 3D. With an initial tilt the liquid keeps the unstretched
/// lattice points below the tilted surface z < D + eta(x, y): stretching the columns instead would give every
/// column the same mass, i.e. a hydrostatically level liquid whose tilt is only a density error.
template <int D, class Fluid, class Boundary>
void place_particles(const SimulationConfig& c, const TankModel& m, Fluid&& fluid, Boundary&& boundary) {
  const double dx = m.dx;
  const int nl = c.boundary_layers;
  auto zc = [&](int k) { return m.layer_z(k); };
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
    const int n_rings = ring_count(R, dx);
    // Rings of one layer at radii rr, about dx apart; alternate rings rotated by half a spacing.
    auto ring = [&](double rr, int parity, auto&& emit) {
      const int count = ring_particles(rr, dx);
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
