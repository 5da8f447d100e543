#pragma once
// Particle storage (structure of arrays) and the cell grid (docs/solver.md section 5). Liquid particles are
// counting-sorted by cell at every step; boundary particles never move and are sorted once. The grid's cell
// side is h plus half a skin and a particle gathers from the cells within two of its own (candidates within
// 2h + skin: about 3.7 per real neighbour in 3D, against 6.4 with cells of 2h), so a stale sort stays valid
// while every particle moved less than skin/2.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slosh::solver::detail {

/// Lanes of the pair loop: arrays are padded by this many entries so a lane block may read past a range.
inline constexpr std::size_t kLanes = 16;
/// Position of padding entries: far from everything (finite, so r^2 stays finite).
inline constexpr double kFar = 1.0e10;
/// Float records of the pair loop: liquid [rho, P/rho^2, c, 0, v (D), 0...] (8 floats), boundary [rho,
/// P/rho^2, c, psi] (psi: the wall's occupancy, walls.cpp; 1 but with wall_occupancy "liquid") (Fluid::rec,
/// Boundary::rec): a neighbour's fields share a cache line.
inline constexpr std::size_t kRecF = 8, kRecB = 4;
inline constexpr std::size_t kRecRho = 0, kRecPRho2 = 1, kRecCs = 2, kRecPsi = 3, kRecV = 4;

template <int D>
using Vec = std::array<double, D>;

/// The rates of a liquid particle from one evaluation, one record of kRate values: acceleration (D), density
/// rate, XSPH correction (D; positions move with v + xs). The pair loop adds every pair's share to both
/// particles' records, so a neighbour's share lands in one cache line.
inline constexpr std::size_t kRate = 8;
template <int D>
struct RateSlot {
  static constexpr std::size_t kAcc = 0, kDrho = D, kXs = D + 1;
};

/// Liquid particles. x_n/v_n/rho_n hold the state at the start of the step (both integrators need it);
/// the rates of the last evaluation are in `rate` (single precision: float like the pair arithmetic, 1e-7
/// relative) or `rate_d` (precision double), kRate values per particle (RateSlot), with drho also in double;
/// p_rho2 = P/rho^2 (per evaluation, from the equation of state); xf (relative to Grid::centre) and rec (rho,
/// p_rho2, the sound speed of the viscosity, v) are the single-precision mirrors of the pair loop.
template <int D>
struct Fluid {
  std::size_t n = 0;
  std::array<std::vector<double>, D> x, v, x_n, v_n, xi;  // xi: initial positions (optional)
  std::vector<double> rho, rho_n, drho, p_rho2;
  std::array<std::vector<float>, D> xf;
  std::vector<float> rec;      ///< kRecF floats per particle
  std::vector<float> rate;     ///< kRate floats per particle (single precision), else empty
  std::vector<double> rate_d;  ///< kRate doubles per particle (double precision), else empty
  std::vector<std::uint32_t> id;
  void resize(std::size_t count, bool track, bool single) {
    n = count;
    const std::size_t np = count + kLanes;
    for (int d = 0; d < D; ++d) {
      x[d].assign(np, kFar);
      for (auto* w : {&v[d], &x_n[d], &v_n[d]}) w->assign(np, 0.0);
      xi[d].assign(track ? np : 0, 0.0);
      xf[d].assign(np, 1.0e10f);
    }
    for (auto* w : {&rho, &rho_n, &drho, &p_rho2}) w->assign(np, 1.0);
    rec.assign(np * kRecF, 1.0f);
    rate.assign(single ? np * kRate : 0, 0.0f);
    rate_d.assign(single ? 0 : np * kRate, 0.0);
    id.assign(np, 0);
  }
  /// fn(rates): the rate records of this run's precision (float* or double*).
  template <class F>
  decltype(auto) with_rates(F&& fn) {
    if (rate.empty()) return fn(rate_d.data());
    return fn(rate.data());
  }
  /// Rate slot k of particle i (RateSlot), in double.
  double rate_at(std::size_t i, std::size_t k) const {
    return rate.empty() ? rate_d[i * kRate + k] : static_cast<double>(rate[i * kRate + k]);
  }
  double accel(int d, std::size_t i) const { return rate_at(i, RateSlot<D>::kAcc + d); }
  double xsph(int d, std::size_t i) const { return rate_at(i, RateSlot<D>::kXs + d); }
  std::size_t bytes() const {
    std::size_t b = id.capacity() * sizeof(std::uint32_t);
    for (int d = 0; d < D; ++d) {
      for (auto* w : {&x[d], &v[d], &x_n[d], &v_n[d], &xi[d]}) b += w->capacity() * sizeof(double);
      b += xf[d].capacity() * sizeof(float);
    }
    for (auto* w : {&rho, &rho_n, &drho, &p_rho2}) b += w->capacity() * sizeof(double);
    b += (rec.capacity() + rate.capacity()) * sizeof(float) + rate_d.capacity() * sizeof(double);
    return b;
  }
};

/// Boundary particles: fixed in the tank frame (dynamic boundary condition, Crespo et al. 2007).
template <int D>
struct Boundary {
  std::size_t n = 0;
  std::array<std::vector<double>, D> x;
  std::vector<double> rho, rho_n, drho, p_rho2;
  std::array<std::vector<float>, D> xf;  ///< single-precision mirrors for the pair loop (see Fluid)
  std::vector<float> rec;                ///< kRecB floats per particle
  std::vector<std::uint8_t> type;
  std::vector<std::uint32_t> id;
  /// wall_occupancy "liquid" (walls.cpp): each particle's kernel sum over a full tank's liquid lattice, and
  /// the ramp of the occupancy psi = clamp((sum W / wref - occ_lo) / occ_span, 0, 1); empty otherwise.
  std::vector<double> wref;
  double occ_lo = 0.0, occ_span = 1.0;
  /// wall_impedance > 0 (walls.cpp): each particle's outward unit wall normal, once after placement; empty
  /// otherwise.
  std::array<std::vector<double>, D> normal;
  void resize(std::size_t count) {
    n = count;
    const std::size_t np = count + kLanes;
    for (int d = 0; d < D; ++d) x[d].assign(np, kFar), xf[d].assign(np, 1.0e10f);
    for (auto* w : {&rho, &rho_n, &drho, &p_rho2}) w->assign(np, 1.0);
    rec.assign(np * kRecB, 1.0f);
    type.assign(np, 0);
    id.assign(np, 0);
  }
  std::size_t bytes() const {
    std::size_t b = type.capacity() + id.capacity() * sizeof(std::uint32_t);
    for (int d = 0; d < D; ++d) b += x[d].capacity() * sizeof(double) + xf[d].capacity() * sizeof(float);
    for (auto* w : {&rho, &rho_n, &drho, &p_rho2}) b += w->capacity() * sizeof(double);
    b += rec.capacity() * sizeof(float);
    b += wref.capacity() * sizeof(double);
    for (int d = 0; d < D; ++d) b += normal[d].capacity() * sizeof(double);
    return b;
  }
};

/// Uniform cell grid over the tank's bounding box (with kReach empty cells of margin on every side, so the
/// neighbour rows of any occupied cell need no clamping).
template <int D>
struct Grid {
  static constexpr int kReach = 2;  ///< neighbour cells on each side (cell side >= (2h + skin) / kReach)
  Vec<D> lo{};
  Vec<D> centre{};  ///< origin of the float position mirrors (halves their magnitude, so their rounding)
  double cell = 1.0, inv_cell = 1.0;
  std::array<int, D> n{};
  std::size_t ncells = 0;
  std::vector<std::uint32_t> fstart, bstart;    ///< first particle of each cell (size ncells + 1)
  std::vector<std::uint32_t> key, perm, count;  ///< sort scratch (doubles are permuted through Fluid::drho)
  double disp = 0.0;    ///< bound on the displacement of any liquid particle since the last sort, m
  double disp_n = 0.0;  ///< the same for the start-of-step positions x_n
  double skin = 0.0;

  void setup(const Vec<D>& lower, const Vec<D>& upper, double side, double skin_) {
    cell = side;
    inv_cell = 1.0 / side;
    skin = skin_;
    ncells = 1;
    for (int d = 0; d < D; ++d) {
      lo[d] = lower[d] - (kReach + 0.5) * side;
      n[d] = static_cast<int>(std::ceil((upper[d] - lo[d]) * inv_cell)) + kReach + 1;
      ncells *= static_cast<std::size_t>(n[d]);
      centre[d] = 0.5 * (lower[d] + upper[d]);
    }
    fstart.assign(ncells + 1, 0);
    bstart.assign(ncells + 1, 0);
    count.assign(ncells + 1, 0);
  }
  /// Integer cell coordinate along d (not clamped).
  int coord(double p, int d) const { return static_cast<int>(std::floor((p - lo[d]) * inv_cell)); }
  bool interior(const std::array<int, D>& c) const {
    for (int d = 0; d < D; ++d)
      if (c[d] < kReach || c[d] > n[d] - 1 - kReach) return false;
    return true;
  }
  std::size_t linear(const std::array<int, D>& c) const {
    if constexpr (D == 2)
      return static_cast<std::size_t>(c[1]) * n[0] + c[0];
    else
      return (static_cast<std::size_t>(c[2]) * n[1] + c[1]) * n[0] + c[0];
  }
  std::array<int, D> unlinear(std::size_t i) const {
    std::array<int, D> c{};
    c[0] = static_cast<int>(i % n[0]);
    if constexpr (D == 2)
      c[1] = static_cast<int>(i / n[0]);
    else {
      c[1] = static_cast<int>((i / n[0]) % n[1]);
      c[2] = static_cast<int>(i / (static_cast<std::size_t>(n[0]) * n[1]));
    }
    return c;
  }
  /// The rows of neighbour cells of cell c: [first, last] linear cell indices, contiguous along x.
  static constexpr int kRows = D == 2 ? 2 * kReach + 1 : (2 * kReach + 1) * (2 * kReach + 1);
  void rows(const std::array<int, D>& c, std::array<std::size_t, 2 * kRows>& out) const {
    int r = 0;
    if constexpr (D == 2) {
      for (int dz = -kReach; dz <= kReach; ++dz) {
        const std::size_t base = static_cast<std::size_t>(c[1] + dz) * n[0];
        out[2 * r] = base + c[0] - kReach;
        out[2 * r + 1] = base + c[0] + kReach;
        ++r;
      }
    } else {
      for (int dz = -kReach; dz <= kReach; ++dz)
        for (int dy = -kReach; dy <= kReach; ++dy) {
          const std::size_t base = (static_cast<std::size_t>(c[2] + dz) * n[1] + (c[1] + dy)) * n[0];
          out[2 * r] = base + c[0] - kReach;
          out[2 * r + 1] = base + c[0] + kReach;
          ++r;
        }
    }
  }
  /// The particle index ranges [first, end) of the neighbour rows of cell c, from `start` (fstart or
  /// bstart).
  void ranges(const std::array<std::size_t, 2 * kRows>& rw, const std::vector<std::uint32_t>& start,
              std::array<std::size_t, 2 * kRows>& out) const {
    for (int r = 0; r < kRows; ++r) out[2 * r] = start[rw[2 * r]], out[2 * r + 1] = start[rw[2 * r + 1] + 1];
  }
  std::size_t bytes() const {
    return (fstart.capacity() + bstart.capacity() + key.capacity() + perm.capacity() + count.capacity()) *
           sizeof(std::uint32_t);
  }
};

}  // namespace slosh::solver::detail
