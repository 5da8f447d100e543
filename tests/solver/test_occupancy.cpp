// The wall occupancy of Adami walls (walls.cpp, docs/solver.md section 8): on the lattice a wall particle
// level with the top liquid layer or below it carries the liquid's own pressure term fully and one above it
// not at all, to 1 % (the mirror image of the liquid is empty there), in 2D, in a 3D box and in a cylinder;
// with "full" and with the dynamic boundary every boundary particle carries it fully; and in a box at rest
// the bottom then carries the liquid's weight, the side walls none of it.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "probes.hpp"
#include "slosh/solver/config_fields.hpp"
#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

using namespace slosh::solver;

namespace {

SimulationConfig tank(int dim, const std::string& spec, const std::string& occupancy) {
  SimulationConfig c;
  c.dim = dim;
  c.tank = slosh::Tank::parse(spec);
  c.fill = 0.4;
  c.dx = 0.1;
  c.formulation = "accurate";
  apply_formulation(c, [](std::string_view f) { return f == "wall_occupancy"; });
  c.wall_occupancy = occupancy;
  c.validate();
  return c;
}

/// The occupancy psi of the side-wall particles of s at the state as placed: {level with the top liquid
/// layer or below and psi < 0.99, above and psi > 0.01, side-wall particles within reach of the liquid
/// lattice}. The ramp's ends are a full layer's kernel sums; beside a wall a layer is cut, and its sums
/// differ from those by up to 0.2 % (psi 0.998 at the first 2D layer). Particles out of reach of the lattice
/// (box edges, wref = 0) keep psi = 1, as published: liquid reaches them only off the lattice.
template <int D>
std::array<std::size_t, 3> misplaced(detail::Sim<D>& s) {
  s.equation_of_state();
  s.wall_state(0.0);
  double top = 0.0;
  for (std::size_t i = 0; i < s.f.n; ++i) top = std::max(top, s.f.x[D - 1][i]);
  std::array<std::size_t, 3> n{};
  for (std::size_t k = 0; k < s.bd.n; ++k) {
    if (s.bd.type[k] != detail::kWall || s.bd.wref[k] == 0.0) continue;
    const double psi = s.bd.rec[k * detail::kRecB + detail::kRecPsi], z = s.bd.x[D - 1][k];
    if (z < top + 0.5 * s.p.dx)
      n[0] += psi < 0.99 ? 1 : 0;
    else
      n[1] += psi > 0.01 ? 1 : 0;
    ++n[2];
  }
  return n;
}

/// Calls check on the occupancy's three test tanks with `wall_occupancy = liquid`: 2D, a 3D box and a
/// cylinder.
template <class F>
void on_three_tanks(F&& check) {
  detail::Sim<2> s2(tank(2, "box:L=1,B=1,H=1", "liquid"));
  check(s2);
  detail::Sim<3> box(tank(3, "box:L=1,B=0.6,H=1", "liquid"));
  check(box);
  detail::Sim<3> cyl(tank(3, "cylinder:R=0.5,H=1", "liquid"));
  check(cyl);
}

}  // namespace

TEST_CASE("wall occupancy: on the lattice, 1 level with the liquid and below, 0 above (2D, box, cylinder)") {
  const auto check = [](auto& s) {
    const auto [below, above, walls] = misplaced(s);
    CAPTURE(walls);
    CHECK(walls > 50);
    CHECK(below == 0);
    CHECK(above == 0);
  };
  on_three_tanks(check);
}

TEST_CASE("wall occupancy: 'full' and the dynamic boundary carry the liquid's term fully everywhere") {
  SimulationConfig paper;
  paper.tank = slosh::Tank::parse("box:L=1,B=0.6,H=1");
  paper.fill = 0.4;
  paper.dx = 0.1;
  for (const auto& c : {tank(3, "box:L=1,B=0.6,H=1", "full"), paper}) {
    detail::Sim<3> s(c);
    s.equation_of_state();
    s.wall_state(0.0);
    std::size_t not_one = 0;
    for (std::size_t k = 0; k < s.bd.n; ++k) not_one += s.bd.rec[k * detail::kRecB + detail::kRecPsi] != 1.0f;
    CAPTURE(c.boundary);
    CHECK(not_one == 0);
    CHECK(s.bd.wref.empty());
  }
}

TEST_CASE("wall occupancy: in a box at rest the bottom carries the liquid's weight, the side walls none") {
  // A frictionless vertical wall carries no vertical force in hydrostatics, so the bottom carries the weight
  // m g N; docs/solver.md section 8 bounds the mean bottom pressure at 1 %. With "full" the wall particles
  // above the surface push the liquid at the contact line down and the bottom carries 1.2 % more
  // (measured: box 1 x 0.6 m, D = 0.7 m, dx 0.1 m, h = 1.59 dx); the check below is the one that
  // distinguishes them. 0.5 s: past the start's transient (the lattice's bottom force is 0.8 % low at t = 0).
  const auto bottom_over_weight = [](const std::string& occupancy) {
    SimulationConfig c = tank(3, "box:L=1,B=0.6,H=1.1", occupancy);
    c.fill = 0.7;
    detail::Sim<3> s(c);
    double sum = 0.0;
    int n = 0;
    while (s.t < 1.0) {
      s.advance(s.dt, 0.0, 0.0);
      s.dt = s.cfl_dt();
      if (s.t < 0.5) continue;
      detail::HealthRow health;
      detail::measure(s, 0.0, health);
      sum += -health.bottom_force / (s.p.mass * s.p.g * static_cast<double>(s.f.n));
      ++n;
    }
    return sum / n;
  };
  const double liquid = bottom_over_weight("liquid"), full = bottom_over_weight("full");
  CAPTURE(liquid);
  CAPTURE(full);
  CHECK(std::abs(liquid - 1.0) < 0.01);
  CHECK(full - 1.0 > 0.01);
}

TEST_CASE("wall occupancy: the reference sums from the cell list equal the brute force over every column") {
  // wref (walls.cpp, Sim::wall_reference) finds the plan columns through the liquid's cell list; the
  // reference here visits every column and level of the full tank's lattice for every side-wall particle.
  const auto check = []<int D>(detail::Sim<D>& s) {
    const double z0 = s.model.layer_z(0), rc = s.ker.support();
    std::size_t compared = 0, off = 0;
    for (std::size_t a = 0; a < s.bd.n; ++a) {
      if (s.bd.type[a] != detail::kWall) continue;
      double ref = 0.0;
      for (std::size_t i = 0; i < s.f.n; ++i) {
        if (std::abs(s.f.x[D - 1][i] - z0) > 1e-6 * s.p.dx) continue;
        for (int k = 0; k < s.model.nz_tank; ++k) {
          double r2 = 0.0;
          for (int d = 0; d < D - 1; ++d) r2 += std::pow(s.bd.x[d][a] - s.f.x[d][i], 2);
          r2 += std::pow(s.bd.x[D - 1][a] - s.model.layer_z(k), 2);
          if (r2 < rc * rc) ref += s.ker.w(std::sqrt(r2));
        }
      }
      off += std::abs(s.bd.wref[a] - ref) > 1e-12 * std::max(ref, 1.0) ? 1 : 0;
      compared += ref > 0.0 ? 1 : 0;
    }
    CHECK(compared > 50);
    CHECK(off == 0);
  };
  on_three_tanks(check);
}
