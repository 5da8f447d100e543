// The requested still-water depth exactly (docs/solver.md section 2), the probe lines of section 3, the force
// windows (peak and impulse over every time step) and the configuration's JSON description.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "probe_io.hpp"
#include "slosh/solver/config_fields.hpp"
#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

using namespace slosh::solver;

namespace {

SimulationConfig study_tank(const char* spec, double fill, double dx) {
  SimulationConfig c;
  c.tank = slosh::Tank::parse(spec);
  c.fill = fill;
  c.dx = dx;
  return c;
}

/// Number of members of an aggregate: the largest n for which T{Any x n} is well-formed.
struct AnyField {
  template <class T>
  operator T() const;  // never defined: only used in an unevaluated context
};
template <class T, std::size_t... I>
constexpr bool brace_constructible(std::index_sequence<I...>) {
  return requires { T{(void(I), AnyField{})...}; };
}
template <class T, std::size_t N = 0>
constexpr std::size_t field_count() {
  if constexpr (brace_constructible<T>(std::make_index_sequence<N + 1>{}))
    return field_count<T, N + 1>();
  else
    return N;
}

}  // namespace

TEST_CASE("placement: the study's depths are exact at dx = 0.05, 0.1, 0.15 and 0.2 m, box and cylinder") {
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"})
    for (double fill : {2.0, 2.85})
      for (double dx : {0.05, 0.1, 0.15, 0.2}) {
        CAPTURE(spec);
        CAPTURE(fill);
        CAPTURE(dx);
        const auto c = study_tank(spec, fill, dx);
        detail::Sim<3> s(c);
        const auto& m = s.model;
        // The layers are fill / round(fill / dx) apart (within half a layer of dx).
        const int layers = static_cast<int>(std::lround(fill / dx));
        CHECK(m.nz_fluid == layers);
        CHECK(m.dz == doctest::Approx(fill / layers).epsilon(1e-12));
        CHECK(std::abs(m.dz - dx) <= 0.5 * dx / layers + 1e-12);
        CHECK(m.depth == doctest::Approx(fill).epsilon(1e-12));
        CHECK(m.height == doctest::Approx(3.0).epsilon(1e-12));
        CHECK(m.height - m.depth == doctest::Approx(3.0 - fill).epsilon(1e-9));
        // The top liquid layer's centre lies dz/2 below the still surface.
        double top = 0, bottom = 1e9;
        for (std::size_t i = 0; i < s.f.n; ++i) top = std::max(top, s.f.x[2][i]);
        for (std::size_t i = 0; i < s.f.n; ++i) bottom = std::min(bottom, s.f.x[2][i]);
        CHECK(top == doctest::Approx(fill - 0.5 * m.dz).epsilon(1e-12));
        CHECK(bottom == doctest::Approx(0.5 * m.dz).epsilon(1e-12));
        // Liquid volume N x (cell area) x dz against the inner volume below the fill, exactly: the box's
        // cells are dx^2 (its sides are whole multiples of dx here); the cylinder's rings hold their integer
        // counts, and the cell area is pi R^2 over the particles of one layer (within 3.5 % of dx^2).
        const double volume = static_cast<double>(s.f.n) * m.particle_volume();
        const double inner = c.tank.base_area() * fill;
        CHECK(volume == doctest::Approx(inner).epsilon(1e-12));
        CHECK(std::abs(m.cell_area / (dx * dx) - 1.0) < (c.tank.is_box() ? 1e-12 : 0.035));
        // Every particle carries the liquid cell's mass: total mass rho0 x volume.
        CHECK(s.p.mass * static_cast<double>(s.f.n) == doctest::Approx(c.rho0 * volume).epsilon(1e-12));
      }
}

TEST_CASE("placement: whole multiples of dx keep the one lattice (k + 1/2) dx bitwise") {
  const auto c = study_tank("box:L=1,B=0.5,H=0.8", 0.5, 0.05);
  detail::Sim<3> s(c);
  CHECK(s.model.uniform);
  CHECK(s.p.mass == c.rho0 * std::pow(0.05, 3));
  std::set<double> zs;
  for (std::size_t i = 0; i < s.f.n; ++i) zs.insert(s.f.x[2][i]);
  for (std::size_t k = 0; k < s.bd.n; ++k) zs.insert(s.bd.x[2][k]);
  for (double z : zs) {
    const double k = z / 0.05 - 0.5;
    CHECK(z == (std::round(k) + 0.5) * 0.05);
  }
}

TEST_CASE("placement: a depth that is not whole layers, air layers and roof above it") {
  // 2.85 m at dx 0.2: 14 layers of 0.2036 m, one air layer of 0.15 m, the roof's first layer at 3.1 m.
  const auto c = study_tank("box:L=3,B=3,H=3", 2.85, 0.2);
  detail::Sim<3> s(c);
  CHECK_FALSE(s.model.uniform);
  CHECK(s.model.nz_fluid == 14);
  CHECK(s.model.nz_tank == 15);
  CHECK(s.model.dz_air == doctest::Approx(0.15).epsilon(1e-12));
  double roof_min = 1e9, wall_top = 0;
  for (std::size_t k = 0; k < s.bd.n; ++k) {
    if (s.bd.type[k] == detail::kRoof) roof_min = std::min(roof_min, s.bd.x[2][k]);
    if (s.bd.type[k] == detail::kWall) wall_top = std::max(wall_top, s.bd.x[2][k]);
  }
  CHECK(roof_min == doctest::Approx(3.1).epsilon(1e-12));
  CHECK(wall_top == doctest::Approx(2.925).epsilon(1e-12));
  // A requested depth at or above the roof is an error naming the fill.
  auto bad = study_tank("box:L=3,B=3,H=3", 3.0, 0.2);
  CHECK_THROWS_WITH_AS(bad.validate(), doctest::Contains("fill depth 3 m is at or above the roof"),
                       slosh::InputError);
}

TEST_CASE("probes: elevation lines at 2h and 3h by default, and the extrapolation to the wall") {
  auto c = study_tank("box:L=3,B=3,H=3", 2.0, 0.2);
  const double h = c.smoothing_length();
  detail::Sim<3> s(c);
  CHECK(s.model.probe_x == doctest::Approx(1.5 - 2 * h));
  CHECK(s.model.probe_x_outer == doctest::Approx(1.5 - 3 * h));
  CHECK(s.model.pressure_x == doctest::Approx(1.5 - h));  // pressure profiles: one h inside (section 3)
  // eta = eta_w + c s^2 is reproduced exactly (s: distance from the wall).
  const double eta_w = 0.3, curv = -0.7;
  auto eta = [&](double x) { return eta_w + curv * (1.5 - x) * (1.5 - x); };
  CHECK(s.model.wall_extrapolation(eta(s.model.probe_x), eta(s.model.probe_x_outer), 0.0, 1) ==
        doctest::Approx(eta_w).epsilon(1e-12));
  // The first mode, eta = A sin(pi x / L): at L/h = 9.4 (dx 0.2) the quadratic reads the wall within 2 %
  // (a straight line through the same two points overshoots by 28 %).
  auto mode = [](double x) { return std::sin(slosh::kPi * x / 3.0); };
  const double w = s.model.wall_extrapolation(mode(s.model.probe_x), mode(s.model.probe_x_outer), 0.0, 1);
  CHECK(std::abs(w - 1.0) < 0.02);
  // Under a ground acceleration the still surface of the tank frame is the plane eta = -(a_g / g) x
  // (normal to the body force (-a_g, -g)), whose slope does not vanish at the wall: removed before the fit,
  // it is read exactly at both walls, with a mode on top of it.
  const double tilt = 0.3;
  for (int side : {1, -1}) {
    auto tilted = [&](double ax) { return -tilt * side * ax + mode(side * ax); };
    CAPTURE(side);
    CHECK(s.model.wall_extrapolation(-tilt * side * s.model.probe_x, -tilt * side * s.model.probe_x_outer,
                                     tilt, side) == doctest::Approx(-tilt * side * 1.5).epsilon(1e-12));
    const double wt =
        s.model.wall_extrapolation(tilted(s.model.probe_x), tilted(s.model.probe_x_outer), tilt, side);
    CHECK(std::abs(wt - (-tilt * side * 1.5 + side)) < 0.02);
  }
  c.probe_inset = 1.4;  // the outer line would lie at the centre
  CHECK_THROWS_WITH_AS(c.validate(), doctest::Contains("probe_inset"), slosh::InputError);
}

TEST_CASE("force window: peak and impulse of a synthetic force series") {
  // F(t) = 100 + a 5 ms spike of 5000 at t = 0.0123 s, sampled at uneven steps; a sample of 50 at the end.
  detail::ForceWindow w;
  double t = 0, impulse = 0, peak = -1e300;
  for (int k = 0; k < 300; ++k) {
    const double dt = 1e-4 * (1.0 + 0.5 * std::sin(k));
    const double F = 100.0 + (std::abs(t + 0.5 * dt - 0.0123) < 0.0025 ? 5000.0 : 0.0);
    w.add_step(F, dt);
    impulse += F * dt, peak = std::max(peak, F);
    t += dt;
  }
  w.add_sample(50.0);
  CHECK(w.hi == 5100.0);
  CHECK(w.lo == 50.0);
  CHECK(w.peak_abs() == 5100.0);
  CHECK(w.impulse == doctest::Approx(impulse).epsilon(1e-14));
  CHECK(w.impulse == doctest::Approx(100.0 * t + 5000.0 * 0.005).epsilon(0.01));
}

TEST_CASE("config: to_json names every field of SimulationConfig") {
  // A field added to SimulationConfig without its row in the field table (and so missing from to_json(),
  // every hash and simulation id) fails here: the JSON holds each field once plus the derived h_m, c0_m_s
  // and motion_detail.
  const SimulationConfig c;
  CHECK(config_fields().size() == field_count<SimulationConfig>());  // a row per field (config_fields.hpp)
  const auto j = c.to_json();
  CHECK(j.size() == field_count<SimulationConfig>() + 3);
  // result_json drops the 8 fields that cannot change a result (threads, out_dir, resume, checkpoint_minutes,
  // quiet, max_memory_fraction, formulation: the named set's own fields are hashed; packing_state: the state
  // read is the one the run would relax to, test_relaxed.cpp).
  const auto r = c.result_json();
  CHECK(r.size() == j.size() - 8);
  CHECK_FALSE(r.contains("formulation"));
  CHECK_FALSE(r.contains("packing_state"));
  for (const char* k : {"probe_inset_m", "precision", "viscosity_wall_factor", "cylinder_liquid"})
    CHECK(r.contains(k));
}
