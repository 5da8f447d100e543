// The pieces of the accurate formulation (docs/solver.md section 8), each against a reference that does not
// come from the code under test: the named formulation's settings and their precedence, the Adami wall
// pressure against a brute-force evaluation of its formula and against hydrostatics, the Fourtakas term on
// a hydrostatic density field, the wall layers liquid can reach (against a run with one more), the resonant
// pulse's excitation, and the sign of the wall's pressure force on liquid in tension.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <vector>

#include "slosh/solver/config_fields.hpp"
#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

using namespace slosh::solver;

TEST_CASE("accurate: the named formulation sets its fields, except those given explicitly") {
  SimulationConfig c;
  c.formulation = "accurate";
  c.alpha = 0.02;
  const auto applied = apply_formulation(c, [](std::string_view f) { return f == "alpha"; });
  CHECK(c.alpha == 0.02);  // given: kept
  CHECK(c.kernel == "wendland-c2");
  CHECK(c.boundary == "adami");
  CHECK(c.density_diffusion == "fourtakas");
  CHECK(c.viscosity_wall_factor == 0.0);
  CHECK(c.xsph == 0.0);
  CHECK(c.shepard_every == 0);
  CHECK(c.coefsound == 15.0);
  CHECK(c.coefh == 0.92);           // the paper's h = 1.59 dx in 3D
  CHECK(c.packing == "relaxed");    // 3D (docs/solver.md section 8)
  CHECK(c.boundary_layers == 3);    // ceil(2h/dx - 1/2): the layers liquid on the wall surface reaches
  CHECK(c.wall_impedance == 64.0);  // on the approach of liquid closer than dx to a wall particle
  CHECK(std::none_of(applied.begin(), applied.end(), [](const auto& s) { return s.field == "alpha"; }));
  c.validate();
  SimulationConfig d;
  d.dim = 2, d.formulation = "accurate";
  apply_formulation(d, [](std::string_view) { return false; });
  CHECK(d.smoothing_length() == doctest::Approx(0.92 * std::sqrt(3.0) * d.dx).epsilon(1e-12));  // 2D too
  CHECK(d.packing == "lattice");  // 2D: its relaxation does not converge; the lattice at alpha 0.01
  CHECK(d.alpha == 0.01);
  SimulationConfig e;
  e.formulation = "accurate";
  apply_formulation(e, [](std::string_view) { return false; });
  CHECK(e.alpha == 0.0025);  // 3D, on the relaxed packing
  // The set changes nothing computed by itself: result_json (every hash) does not hold it; run.json does.
  CHECK(c.to_json().at("formulation") == "accurate");
  CHECK_FALSE(c.result_json().contains("formulation"));
  SimulationConfig p;
  CHECK(apply_formulation(p, [](std::string_view) { return false; }).empty());  // "paper": the defaults
  CHECK(p.result_json() == SimulationConfig{}.result_json());
  p.formulation = "precise";
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("formulation"), slosh::InputError);
}

namespace {

/// Adami, Hu & Adams (2012) eq. 27 at boundary particle k of a 2D box from every liquid particle (no cells),
/// in the tank frame's body force (-ag, -g), plus the acoustic pressure wall_z max(u_n, 0) of the velocity
/// along the wall's outward normal (the faces the particle lies behind; at a corner their diagonal) of the
/// liquid closer than dx, weighted (1 - r^2/dx^2) W / sum W: the two parts of the pressure before the clamp.
struct AdamiParts {
  double extrapolated = 0, acoustic = 0;
  /// The acoustic term with |u_n| and g_wf = 1 for every particle closer than dx: the scale of its rounding.
  double acoustic_scale = 0;
};
double side(double v, double lo, double hi) { return v > hi ? 1.0 : (v < lo ? -1.0 : 0.0); }
AdamiParts adami_brute(const detail::Sim<2>& s, std::size_t k, double ag) {
  constexpr int D = 2;
  const double n[D] = {side(s.bd.x[0][k], -s.model.half_x, s.model.half_x),
                       side(s.bd.x[1][k], 0.0, s.model.height)};
  const double nn = std::hypot(n[0], n[1]);
  double w = 0, pw = 0, un = 0, un_abs = 0;
  for (std::size_t b = 0; b < s.f.n; ++b) {
    double r2 = 0, bdr = 0;
    for (int d = 0; d < D; ++d) {
      const double dr = s.bd.x[d][k] - s.f.x[d][b];
      r2 += dr * dr;
      bdr += (d == 0 ? -ag : d == D - 1 ? -s.p.g : 0.0) * dr;
    }
    if (r2 >= s.p.rc2) continue;
    const double W = s.ker.w(std::sqrt(r2)), rho = s.f.rho[b];
    w += W;
    pw += W * (s.f.p_rho2[b] * rho * rho + rho * bdr);
    const double g = std::max(1.0 - r2 / (s.p.dx * s.p.dx), 0.0);
    un += g * W * (n[0] * s.f.v[0][b] + n[1] * s.f.v[1][b]) / nn;
    un_abs += (g > 0 ? W : 0.0) * std::abs(n[0] * s.f.v[0][b] + n[1] * s.f.v[1][b]) / nn;
  }
  if (w == 0) return {};
  return {pw / w, s.p.wall_z * std::max(un / w, 0.0), s.p.wall_z * un_abs / w};
}

/// The 2D test tank (0.6 m wide, 0.3 m of liquid at dx 0.02 m) on the accurate formulation.
SimulationConfig accurate_tank_2d(const char* precision) {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.5");
  c.fill = 0.3;
  c.dx = 0.02;
  c.formulation = "accurate";
  c.precision = precision;
  apply_formulation(c, [](std::string_view) { return false; });
  return c;
}

}  // namespace

TEST_CASE("accurate: the Adami wall pressure equals its formula summed over all liquid particles") {
  SimulationConfig c = accurate_tank_2d("single");
  c.initial_tilt = 0.04;  // not at rest: the sums are not symmetric
  // The cell gather equals the brute-force sum: to double round-off, and in single precision (the pair
  // loop's float mirrors) to a worst-case float accumulation, n eps = 30 neighbours x 6e-8 < 2e-6 of rho g D,
  // plus, in the acoustic term, the rounding of g = 1 - r^2/dx^2 from the float positions (relative to the
  // grid centre, |x| <= 0.3 m): |d r^2| <= 2 r |d r| <= 2 dx x 2 x 2^-24 x 0.3 m, so |d g| <= 3.6e-6, against
  // the term's scale with g = 1 and |u_n| (AdamiParts::acoustic_scale): 1e-5.
  // The liquid displaced by up to 0.35 dx off its lattice (some of it closer to a wall particle than dx) in a
  // swirl of 0.1 m/s, v = 0.1 (sin(k z), -sin(k x)) with k = 10/m: it approaches some wall particles and
  // leaves others.
  std::size_t wet = 0, bottom = 0;
  for (const auto& [precision, eps_sum, eps_acoustic] :
       {std::tuple{"double", 1e-9, 1e-9}, std::tuple{"single", 2e-6, 1e-5}}) {
    c.precision = precision;
    detail::Sim<2> s(c);
    for (std::size_t a = 0; a < s.f.n; ++a) {
      const double x = s.f.x[0][a], z = s.f.x[1][a];
      s.f.x[0][a] += 0.35 * c.dx * std::sin(31 * z), s.f.x[1][a] += 0.35 * c.dx * std::sin(37 * x);
    }
    s.sort_fluid(false);
    for (std::size_t a = 0; a < s.f.n; ++a)
      s.f.v[0][a] = 0.1 * std::sin(10 * s.f.x[1][a]), s.f.v[1][a] = -0.1 * std::sin(10 * s.f.x[0][a]);
    s.equation_of_state();
    const double ag = 1.5;
    s.wall_state(ag);
    double worst = 0;
    wet = 0;
    // beta rho0 c0 with beta = 64 and c0 = 15 sqrt(g D) (docs/solver.md section 8)
    CHECK(s.p.wall_z == doctest::Approx(64 * 1000.0 * 15.0 * std::sqrt(9.81 * c.fill)).epsilon(1e-12));
    std::size_t approached = 0, dry = 0, stale = 0;
    for (std::size_t k = 0; k < s.bd.n; ++k) {
      const auto [extrapolated, acoustic, acoustic_scale] = adami_brute(s, k, ag);
      const double P = s.pressure(s.bd.rho[k]), ref = std::max(extrapolated + acoustic, 0.0);
      const double bound = eps_sum * s.p.rho0 * s.p.g * c.fill + eps_acoustic * acoustic_scale;
      worst = std::max(worst, std::abs(P - ref) / bound);
      wet += ref > 0 ? 1 : 0;
      dry += ref == 0 ? 1 : 0;
      approached += acoustic > 0.01 * s.p.rho0 * s.p.g * c.fill ? 1 : 0;  // the term is exercised
      // What the pair loop reads is the state of that density, bit for bit (the pass gives P <= 0 rest's
      // state without the equation of state).
      double p_rho2 = 0;
      std::array<float, detail::kRecB> rec{};
      s.eos(s.bd.rho[k], p_rho2, rec.data());
      stale += p_rho2 != s.bd.p_rho2[k] ? 1 : 0;
      for (std::size_t i = 0; i < detail::kRecB; ++i)
        stale += i != detail::kRecPsi && rec[i] != s.bd.rec[k * detail::kRecB + i] ? 1 : 0;
    }
    CAPTURE(approached);
    CHECK(approached > 10);
    CAPTURE(dry);
    CHECK(dry > 10);
    CHECK(stale == 0);
    CAPTURE(precision);
    CHECK(worst < 1.0);  // the error over its bound
  }
  double worst_rest = 0;
  // At rest (no tilt, ag = 0) the bottom's first layer, dx/2 below the liquid, carries the hydrostatic
  // pressure rho0 g (D + dx/2) to the liquid's own density error (about g D / c0^2 = 0.4 % at c0 = 15
  // sqrt(gD)) and the kernel sums' (the lattice's Shepard sums of W are exact to 1e-3): 1 %.
  c.initial_tilt = 0;
  detail::Sim<2> r(c);
  r.equation_of_state();
  r.wall_state(0.0);
  for (std::size_t k = 0; k < r.bd.n; ++k) {
    const double z = r.bd.x[1][k], x = r.bd.x[0][k];
    if (z > 0 || z < -r.p.dx || std::abs(x) > r.model.half_x - 2 * r.p.h) continue;
    ++bottom;
    const double expected = r.p.rho0 * r.p.g * (c.fill - z);
    worst_rest = std::max(worst_rest, std::abs(r.pressure(r.bd.rho[k]) / expected - 1));
  }
  CAPTURE(wet);
  CAPTURE(bottom);
  CHECK(wet > 50);
  CHECK(bottom > 10);
  CHECK(worst_rest < 0.01);
}

TEST_CASE("accurate: liquid shaken against the walls never reaches a fourth layer, which changes nothing") {
  // Layer k lies (k + 1/2) dx behind the wall surface: at h = 1.59 dx a liquid particle reaches the fourth
  // (3.5 dx) only from 0.32 dx past the surface. Shaken at 0.5 g the liquid runs up one wall and falls on the
  // other; in double precision the run with four layers equals the accurate set's three to round-off (their
  // grids differ, so the sums run in another order: 1e-16 per sum over 2000 steps, bound 1e-9 dx).
  SimulationConfig c = accurate_tank_2d("double");
  REQUIRE(c.boundary_layers == 3);
  SimulationConfig c4 = c;
  c4.boundary_layers = 4;
  detail::Sim<2> s3(c), s4(c4);
  const double ag0 = 0.5 * s3.p.g, dx = c.dx, reach = 3.0 * dx;  // beyond 3 dx behind the surface: layer 4
  const auto& m = s4.model;
  double closest = 1e9;  // smallest distance from a liquid particle to a fourth-layer particle, m
  for (int k = 0; k < 2000; ++k) {
    const double ag = ag0 * std::sin(2.0 * M_PI * 1.2 * s4.t),
                 agh = ag0 * std::sin(2.0 * M_PI * 1.2 * (s4.t + 0.5 * s4.dt));
    const double h = s4.dt;
    s3.advance(h, ag, agh);
    s4.advance(h, ag, agh);
    s4.dt = s3.dt = std::min(s3.cfl_dt(), s4.cfl_dt());
    if (k % 50 != 49) continue;
    for (std::size_t b = 0; b < s4.bd.n; ++b) {
      const double x = s4.bd.x[0][b], z = s4.bd.x[1][b];
      if (std::abs(x) < m.half_x + reach && z > -reach && z < m.height + reach) continue;
      for (std::size_t a = 0; a < s4.f.n; ++a)
        closest = std::min(closest, std::hypot(s4.f.x[0][a] - x, s4.f.x[1][a] - z));
    }
  }
  std::vector<double> x3(2 * s3.f.n), x4(2 * s4.f.n);
  REQUIRE(s3.f.n == s4.f.n);
  for (std::size_t a = 0; a < s3.f.n; ++a)
    for (int d = 0; d < 2; ++d) x3[2 * s3.f.id[a] + d] = s3.f.x[d][a], x4[2 * s4.f.id[a] + d] = s4.f.x[d][a];
  double worst = 0, moved = 0;
  for (std::size_t i = 0; i < x3.size(); ++i) worst = std::max(worst, std::abs(x3[i] - x4[i]));
  for (std::size_t a = 0; a < s4.f.n; ++a) moved = std::max(moved, std::abs(s4.f.v[0][a]));
  CAPTURE(closest / dx);
  CAPTURE(worst / dx);
  CAPTURE(s4.t);
  CHECK(moved > 0.1);  // the liquid really sloshes (m/s)
  CHECK(closest > 2.0 * s4.p.h);
  CHECK(worst < 1e-9 * dx);
}

TEST_CASE("accurate: the Fourtakas density diffusion vanishes on a hydrostatic density field") {
  // Two liquid particles at rest, b above a, with the densities of hydrostatic pressure (Tait inverted):
  // Molteni & Colagrossi diffuse their difference; Fourtakas et al. subtract the hydrostatic part first.
  SimulationConfig c;
  c.dim = 2;
  c.kernel = "wendland-c2";
  c.delta = 0.1;
  c.fill = 2.0;
  c.coefsound = 15;
  const detail::Sim<2> s(c, false);
  const double dz = 0.6 * s.p.h;
  auto rho_at = [&](double depth) {
    return s.p.rho0 * std::pow(1.0 + s.p.rho0 * s.p.g * depth / s.p.B, 1.0 / s.p.gamma);
  };
  const double ra = rho_at(1.0), rb = rho_at(1.0 - dz);
  auto diffusion = [&](bool fourtakas) {
    detail::RateOp<2, KernelKind::WendlandC2, double, true> op{detail::PairConsts<double>(s.p), s.ker, {}};
    op.rhoa = ra, op.diffuse = 1.0;
    if (fourtakas) op.hydro = {0.0, -s.p.g * s.p.rho0 / (s.p.c0 * s.p.c0)};
    typename decltype(op)::Acc acc{};
    const double vb[2] = {0, 0};
    op.math<true>(acc, 0, true, detail::Rab<2>{0.0, 0.0, -dz}, dz * dz, vb, rb, 0.0, 0.0);
    return acc.cont[0];
  };
  const double molteni = diffusion(false), fourtakas = diffusion(true);
  CAPTURE(molteni);
  CAPTURE(fourtakas);
  CHECK(std::abs(molteni) > 0);
  // What is left is the change of the sound speed with depth, which the pairwise form (theirs and its first
  // order here) does not see: d rho / dP = (1 + P/B)^(1/gamma - 1) / c0^2, 1.3 % below 1/c0^2 at 1 m here.
  const double P = s.p.rho0 * s.p.g * (1.0 - 0.5 * dz);
  const double left = 1.0 - std::pow(1.0 + P / s.p.B, 1.0 / s.p.gamma - 1.0);
  CAPTURE(left);
  CHECK(std::abs(fourtakas / molteni) < 1.1 * left);
  CHECK(std::abs(fourtakas / molteni) > 0.9 * left);
}

TEST_CASE("accurate: a resonant pulse is a0 sin(2 pi f t) for its cycles, then nothing") {
  const auto e = Excitation::parse("harmonic:a0=0.1g,f=0.5,cycles=2");
  CHECK(e.cycles == 2.0);
  CHECK(e.at(0.5) == doctest::Approx(0.1 * slosh::kGravity));  // sin(pi/2)
  CHECK(e.at(3.5) == doctest::Approx(-0.1 * slosh::kGravity));
  CHECK(e.at(4.0) == 0.0);
  CHECK(e.at(7.3) == 0.0);
  CHECK(e.peak(4.5, 9.0) == 0.0);
  CHECK(e.peak(0.0, 9.0) == doctest::Approx(0.1 * slosh::kGravity));
  CHECK(Excitation::parse("harmonic:a0=0.1g,f=0.5").at(8.5) == doctest::Approx(0.1 * slosh::kGravity));
  for (const char* bad : {"harmonic:a0=0.1g,f=0.5,cycles=0", "harmonic:a0=0.1g,f=0.5,cycles=two",
                          "harmonic:a0=0.1g,f=0.5,cycles=-1", "harmonic:a0=0.1g,f=0.5,cycle=2"})
    CHECK_THROWS_AS(Excitation::parse(bad), slosh::InputError);
}

TEST_CASE("accurate: an Adami wall pushes liquid away but never pulls it in, however low its pressure") {
  // Liquid particle a in tension (P < 0, as after a roof impact) dx/2 from a wall particle b at rho0, P = 0
  // (the wall's pressure is floored at 0, walls.cpp). The pair's acceleration of a along r_ab = x_a - x_b
  // (away from the wall) is -m F (P_a/rho_a^2 + P_b/rho_b^2) |r_ab| with F = W'(r)/r < 0: attraction when
  // the sum is negative. A rigid wall cannot pull, so Adami walls floor the sum at 0; the dynamic boundary
  // (the paper's, unchanged) keeps it.
  auto push = [](const std::string& boundary, double pa) {
    SimulationConfig c;
    c.dim = 2;
    c.kernel = "wendland-c2";
    c.boundary = boundary;
    c.viscosity_wall_factor = 0.0;
    const detail::Sim<2> s(c, false);
    detail::RateOp<2, KernelKind::WendlandC2, double, true> op{
        detail::PairConsts<double>(s.p.wall_pairs()), s.ker, {}};
    op.rhoa = s.p.rho0, op.p_rho2_a = pa / (s.p.rho0 * s.p.rho0);
    typename decltype(op)::Acc acc{};
    const double vb[2] = {0, 0}, r = 0.5 * c.dx;
    op.math<false>(acc, 0, true, detail::Rab<2>{r, 0.0, 0.0}, r * r, vb, s.p.rho0, 0.0, 0.0);
    return acc.acc[0][0];  // along +x: away from the wall particle
  };
  CHECK(push("dynamic", -2000.0) < 0.0);                    // pulled towards b
  CHECK(push("adami", -2000.0) == 0.0);                     // not pulled
  CHECK(push("adami", 2000.0) > 0.0);                       // pushed away
  CHECK(push("adami", 2000.0) == push("dynamic", 2000.0));  // as before when the sum is positive
  CHECK(push("adami", 2000.0) == -push("dynamic", -2000.0));
}
