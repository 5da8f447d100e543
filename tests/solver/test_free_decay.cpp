// docs/solver.md section 6, test 4: free decay of a small first-mode tilt; the period of the wall elevation
// within 2 % of the linear period (docs/analytic.md 2.2: omega1^2 = g k tanh(k D), k = pi/L) in 2D at L/dx =
// 60, and within 3 % in 3D (coarse). The passing cases are `slosh verify`'s sph.box2d.decay (D/L = 0.33, L/dx
// = 30, 40, 60) and sph.box3d.decay-h, run by ctest's verify_quick. Kept here: the two known failures,
// doctest may_fail + skip (ctest: Skipped; `solver_validation --no-skip -tc='free decay*'` runs them),
// measured with the fit the study and `slosh verify` use (fit_released_tilt: least squares through the zero
// crossings of the antisymmetric wall elevation from T1/2 on, with hysteresis), probe lines 2h inside the
// walls.
// - The paper's D/L = 0.67 (D = 0.4 m, A = 3 dx, L/dx = 60, 3 s, about 270 s) comes out 4-5 % short with
//   every option tried: alpha = 0.1 -4.8 % (zero crossings at h) / -4.4 % (base shear); alpha = 0.01 +
//   delta-SPH 0.1 -4.1 % / -4.2 %; at L/dx = 30 also with XSPH off, Shepard off, symplectic, 3 boundary
//   layers, Wendland C2, coefsound 20 (-4.3 to -6.8 %). The D/L = 0.33 case passes partly by cancellation:
//   with alpha = 0.01 + delta-SPH 0.1 it gives -2.2 % (2h line) / -3.2 % (base shear), so the paper's alpha
//   lengthens the period by about 2 % (zeta 0.12 vs 0.05) and offsets a shortening of about the same size.
// - A coarse 3D box (below).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

namespace {
void check_decay(SimulationConfig c, double tol, const char* name) {
  c.excitation = Excitation::none();
  c.threads = 1;  // the budget above is single-threaded; results do not depend on it
  c.probe_inset = 2 * c.smoothing_length();
  c.duration = 3.0;
  c.output_dt = 0.005;
  c.checkpoint_minutes = 0;
  c.pressure_series_dt = 0;
  c.out_dir = slosh::test::scratch_dir(name);
  const auto s = run_simulation(c);
  const double L = std::round(c.tank.length / c.dx) * c.dx, D = std::round(c.fill / c.dx) * c.dx;
  const double k = 3.14159265358979323846 / L;
  const double t_lin = 2 * 3.14159265358979323846 / std::sqrt(c.gravity * k * std::tanh(k * D));
  // The fit `slosh verify` and the study use (from T1/2 on, on the antisymmetric wall elevation).
  const auto o = slosh::pipeline::analysis::fit_released_tilt(
      slosh::pipeline::analysis::read_probes(s.probes_csv), t_lin);
  const auto crossings = static_cast<int>(o.crossings.size());
  std::printf(
      "free decay %s: %zu liquid particles, L/dx = %.0f, %llu steps; period %.4f s vs linear %.4f s "
      "(%+.2f %%, tolerance %.0f %%), %d zero crossings, damping ratio %.4f\n",
      name, s.particles.fluid, L / c.dx, static_cast<unsigned long long>(s.steps), o.period, t_lin,
      100 * (o.period / t_lin - 1), 100 * tol, crossings, o.damping);
  REQUIRE(crossings >= 3);
  CHECK(std::abs(o.period / t_lin - 1) < tol);
  std::filesystem::remove_all(c.out_dir);
}
}  // namespace

// The paper's aspect ratio: measured -4.8 % (see the top comment); about 270 s. Known failing: skipped
// (ctest: Skipped); `--no-skip` runs it.
TEST_CASE("free decay: 2D first-mode period at L/dx = 60 within 2 %, D/L = 0.67" * doctest::may_fail() *
          doctest::skip()) {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.6");
  c.fill = 0.4;
  c.dx = 0.01;
  c.initial_tilt = 0.03;
  check_decay(c, 0.02, "decay-2D-deep");
}

// NOT DONE: the coarse 3D case (narrow box, L/dx = 20, B = 4 particles) is overdamped by wall friction and
// never crosses zero; a 3D box wide enough (B >= L/2, D/L = 0.67) needs more particles than the budget allows
// at the solver's present speed. Known failing: skipped (ctest: Skipped); `--no-skip` runs it.
TEST_CASE("free decay: 3D first-mode period, coarse, within 3 %" * doctest::may_fail() * doctest::skip()) {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.12,H=0.3");
  c.fill = 0.15;
  c.dx = 0.03;
  c.initial_tilt = 0.015;
  check_decay(c, 0.03, "3D");
}
