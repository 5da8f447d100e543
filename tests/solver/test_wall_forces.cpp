// The forces on the walls are the reaction to the momentum equation (docs/solver.md section 3): the force the
// rate loop sums on the boundary particles, and the probe's, equal minus the liquid's momentum rate from its
// wall pairs. The liquid-liquid pair terms cancel in the sum of m_a dv_a/dt (they are antisymmetric), so sum
// m_a a_a = M (body force) - F_walls.
#include <doctest/doctest.h>

#include <cmath>

#include "probes.hpp"
#include "slosh/solver/config_fields.hpp"
#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

using namespace slosh::solver;

namespace {

template <int D>
void check_reaction(SimulationConfig c) {
  c.precision = "double";  // the cancellation of the liquid-liquid pairs is then exact to round-off
  c.excitation = Excitation::harmonic(0.2 * slosh::kGravity, 1.0);
  c.checkpoint_minutes = 0;
  detail::Sim<D> s(c);
  // Some steps of forced sloshing, so that the liquid moves against every wall.
  const double ag_end = 0.2 * slosh::kGravity;
  for (int k = 0; k < 40; ++k) s.advance(s.dt, ag_end, ag_end), s.dt = s.cfl_dt();
  s.ensure_grid(false);
  s.equation_of_state();
  const double ag = 1.5;
  const auto st = s.evaluate(ag);
  double momentum_x = 0, momentum_z = 0, scale = 0;
  for (std::size_t a = 0; a < s.f.n; ++a) {
    momentum_x += s.p.mass * s.f.accel(0, a);
    momentum_z += s.p.mass * s.f.accel(D - 1, a);
    scale += s.p.mass * std::abs(s.f.accel(D - 1, a) + s.p.g);
  }
  const double M = s.p.mass * static_cast<double>(s.f.n);
  // Body forces per unit mass in the tank frame: -a_g along x, -g along z.
  const double walls_x = -(momentum_x - M * (-ag));
  CAPTURE(walls_x);
  CAPTURE(st.wall_fx);
  CHECK(st.wall_fx == doctest::Approx(walls_x).epsilon(1e-9).scale(scale));
  // The probe at output times runs the same pair function (in double): the same force.
  detail::HealthRow hr;
  const auto row = detail::measure<D>(s, ag, hr);
  CHECK(row.shear == doctest::Approx(walls_x).epsilon(1e-9).scale(scale));
  // Vertically the liquid's weight presses on the walls (bottom, walls and roof together): -M g, to within
  // the liquid's vertical momentum rate under 0.2 g of horizontal shaking (a few % of M g here).
  const double walls_z = -(momentum_z - M * (-s.p.g));
  CHECK(walls_z == doctest::Approx(-M * s.p.g).epsilon(0.05));
}

}  // namespace

TEST_CASE("wall forces: the force on the walls is minus the liquid's momentum rate from its wall pairs, 2D") {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.3");
  c.fill = 0.2;
  c.dx = 0.02;
  check_reaction<2>(c);
}

TEST_CASE("wall forces: the same in 3D, cylinder with ring liquid (boundary and liquid masses differ)") {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("cylinder:R=0.3,H=0.3");
  c.fill = 0.22;
  c.dx = 0.04;
  check_reaction<3>(c);
}

TEST_CASE("wall forces: the same with the accurate formulation's Adami walls (pressure from the liquid)") {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.3");
  c.fill = 0.2;
  c.dx = 0.02;
  c.formulation = "accurate";
  apply_formulation(c, [](std::string_view) { return false; });
  check_reaction<2>(c);
}
