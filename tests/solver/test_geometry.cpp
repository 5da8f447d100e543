// Geometry (docs/solver.md section 2) and configuration validation.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

using namespace slosh::solver;

TEST_CASE("geometry: the paper's four tanks at dx = 0.05 m, counts within a few percent of the paper") {
  // docs/study.md §6: 139 240 / 198 417 (rectangular 67 / 95 %), 151 280 / 215 574 (circular 67 / 95 %).
  struct Row {
    const char* tank;
    double fill, paper;
  } rows[] = {{"box:L=3,B=3,H=3", 2.0, 139240},
              {"box:L=3,B=3,H=3", 2.85, 198417},
              {"cylinder:R=1.744,H=3", 2.0, 151280},
              {"cylinder:R=1.744,H=3", 2.85, 215574}};
  for (const auto& r : rows) {
    SimulationConfig c;
    c.tank = slosh::Tank::parse(r.tank);
    c.fill = r.fill;
    c.dx = 0.05;
    const auto n = count_particles(c);
    const double diff = (static_cast<double>(n.fluid) - r.paper) / r.paper;
    std::printf("%-22s fill %.2f m: liquid %zu (paper %.0f, %+.2f %%), boundary %zu\n", r.tank, r.fill,
                n.fluid, r.paper, 100 * diff, n.boundary);
    // docs/solver.md section 2: "this placement gives counts within a few percent" -> 5 %.
    CHECK(std::abs(diff) < 0.05);
    // Liquid volume N dx^3 equals the inner volume below the fill within one layer of particles.
    const double vol = n.fluid * std::pow(c.dx, 3), inner = c.tank.base_area() * c.fill;
    CHECK(std::abs(vol - inner) / inner < 0.03);
  }
}

TEST_CASE("geometry: cylinder walls are smooth rings at R + (k + 1/2) dx, boundary layers as asked") {
  for (int layers : {2, 3}) {
    SimulationConfig c;
    c.tank = slosh::Tank::parse("cylinder:R=0.5,H=0.6");
    c.fill = 0.3;
    c.dx = 0.05;
    c.boundary_layers = layers;
    detail::Sim<3> s(c);
    int on_rings = 0, walls = 0;
    for (std::size_t k = 0; k < s.bd.n; ++k) {
      if (s.bd.type[k] != detail::kWall) continue;
      ++walls;
      const double r = std::hypot(s.bd.x[0][k], s.bd.x[1][k]);
      const double layer = (r - 0.5) / c.dx - 0.5;
      if (std::abs(layer - std::round(layer)) < 1e-9 && std::round(layer) < layers) ++on_rings;
    }
    CHECK(walls > 0);
    CHECK(on_rings == walls);
  }
}

// The default liquid lies on rings at (q + 1/2) R / n: at every angle the outermost liquid is dx/2 inside the
// inner surface (one dx from the first wall ring), as on the box's flat walls.
TEST_CASE("geometry: cylinder liquid on rings conforms to the wall, 'cartesian' keeps the paper's lattice") {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("cylinder:R=0.5,H=0.6");
  c.fill = 0.3;
  c.dx = 0.05;
  const double R = 0.5;
  detail::Sim<3> rings(c);
  std::size_t per_layer = 0, outer = 0;
  for (std::size_t i = 0; i < rings.f.n; ++i) {
    const double r = std::hypot(rings.f.x[0][i], rings.f.x[1][i]);
    // Every particle lies on a ring radius (q + 1/2) dx (R / dx = 10 here).
    const double q = r / c.dx - 0.5;
    CHECK(std::abs(q - std::round(q)) < 1e-9);
    if (rings.f.x[2][i] < c.dx) ++per_layer;
    if (std::abs(r - (R - 0.5 * c.dx)) < 1e-9) ++outer;
  }
  // Liquid area per layer N dx^2 = pi R^2 within 1 % (integer ring counts round each ring by < 1/2).
  CHECK(std::abs(per_layer * c.dx * c.dx / (slosh::kPi * R * R) - 1.0) < 0.01);
  // The outermost ring is complete: round(2 pi (R - dx/2) / dx) = 60 particles per layer, 6 layers.
  CHECK(outer == 60 * 6);

  c.cylinder_liquid = "cartesian";
  detail::Sim<3> cart(c);
  double rmax = 0;
  for (std::size_t i = 0; i < cart.f.n; ++i)
    rmax = std::max(rmax, std::hypot(cart.f.x[0][i], cart.f.x[1][i]));
  CHECK(rmax <= R - 0.5 * c.dx + 1e-12);
  c.cylinder_liquid = "polar";
  CHECK_THROWS_WITH_AS(c.validate(), doctest::Contains("cylinder_liquid"), slosh::InputError);
}

TEST_CASE("geometry: hydrostatic initial density and the first-mode tilt") {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=1,B=0.2,H=0.8");
  c.fill = 0.4;
  c.dx = 0.05;
  c.initial_tilt = 0.06;  // above dx: the lattice points below eta = A sin(pi x / L) change by 1-2 layers
  detail::Sim<3> s(c);
  // The liquid keeps the lattice points below the tilted surface: at x = 0.475 m eta = +0.0598 m (top centre
  // 0.425 m), at x = -0.475 m eta = -0.0598 m (top centre 0.325 m).
  double top_pos = -1, top_neg = -1;
  for (std::size_t i = 0; i < s.f.n; ++i) {
    if (s.f.x[0][i] > 0.45) top_pos = std::max(top_pos, s.f.x[2][i]);
    if (s.f.x[0][i] < -0.45) top_neg = std::max(top_neg, s.f.x[2][i]);
    // Tait inverted at P = rho0 g (surface - z): density above rho0 below the surface.
    CHECK(s.f.rho[i] >= 1000.0);
  }
  CHECK(top_pos > top_neg + 0.02);
  CHECK(detail::bessel_j1_prime_zero() == doctest::Approx(1.8411837813).epsilon(1e-9));
}

TEST_CASE("config: validate names the field, and excitation parsing") {
  SimulationConfig c;
  CHECK_NOTHROW(c.validate());
  auto bad = [](auto edit, const char* field) {
    SimulationConfig k;
    edit(k);
    CHECK_THROWS_WITH_AS(k.validate(), doctest::Contains(field), slosh::InputError);
  };
  bad([](SimulationConfig& k) { k.dx = -1; }, "dx");
  bad([](SimulationConfig& k) { k.kernel = "gauss"; }, "kernel");
  bad([](SimulationConfig& k) { k.integrator = "euler"; }, "integrator");
  bad([](SimulationConfig& k) { k.dim = 4; }, "dim");
  bad([](SimulationConfig& k) { k.fill = 3.5; }, "fill");
  bad([](SimulationConfig& k) { k.boundary_layers = 9; }, "boundary_layers");
  bad([](SimulationConfig& k) { k.pressure_times = {99.0}; }, "pressure_times");
  bad(
      [](SimulationConfig& k) {
        k.dim = 2;
        k.tank = slosh::Tank::parse("cylinder:R=1,H=2");
        k.fill = 1;
      },
      "dim");
  const auto h = Excitation::parse("harmonic:a0=0.02g,f=0.4");
  CHECK(h.kind == Excitation::Kind::Harmonic);
  CHECK(h.at(0.625) == doctest::Approx(0.02 * 9.81));  // sin(2 pi 0.4 0.625) = 1
  CHECK(Excitation::parse("none").at(1.0) == 0.0);
  CHECK_THROWS_AS(Excitation::parse("harmonic:a0=0.02g"), slosh::InputError);
  CHECK_THROWS_AS(Excitation::parse("harmonic:a0=0.02g,f=0.4,x=1"), slosh::InputError);
  CHECK_THROWS_AS(Excitation::parse("sine"), slosh::InputError);
  // Memory estimate below the machine and counts agree with the allocation.
  const auto e = estimate(c);
  CHECK(e.particles.fluid == 144000);
  CHECK(e.bytes_per_particle < 200.0);
}
