// solver.md section 6, test 5: small-amplitude harmonic base motion away from resonance; the wall elevation
// against the linear modal solution (analytic.md 2.1 closed form, undamped, from rest, modes n = 1, 3, ...,
// 39; eta(L/2) = sum 4L/(n^2 pi^2) A_n/g, A_n = omega_n^2 D_n): correlation >= 0.95 and peak within 10 % over
// the first 10 s. The closed form is computed here, independently of the solver. Case: 2D L = 0.6 m, D = 0.4
// m (the paper's D/L = 0.67), dx = 0.03 m (L/dx = 20, chosen for the 10 s budget), forcing at half the first
// natural frequency with a0 = 0.01 g (a wall amplitude of a few mm, linear).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

namespace {
constexpr double kPi = 3.14159265358979323846;

double modal_wall_eta(double t, double a0, double Om, double L, double D, double g) {
  double eta = 0;
  for (int n = 1; n < 40; n += 2) {
    const double k = n * kPi / L, w2 = g * k * std::tanh(k * D), w = std::sqrt(w2);
    const double Dn = -a0 / (w2 - Om * Om) * (std::sin(Om * t) - Om / w * std::sin(w * t));
    eta += 4 * L / (n * n * kPi * kPi) * w2 * Dn / g;
  }
  return eta;
}
}  // namespace

TEST_CASE("harmonic: 2D wall elevation vs the linear modal solution, 10 s, off resonance") {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.6");
  c.fill = 0.4;
  c.dx = 0.03;
  const double L = std::round(c.tank.length / c.dx) * c.dx, D = std::round(c.fill / c.dx) * c.dx;
  const double k1 = kPi / L, w1 = std::sqrt(c.gravity * k1 * std::tanh(k1 * D));
  const double f = 0.5 * w1 / (2 * kPi), a0 = 0.01 * c.gravity;
  c.excitation = Excitation::harmonic(a0, f);
  c.duration = 10.0;
  c.output_dt = 0.01;
  c.checkpoint_minutes = 0;
  c.pressure_series_dt = 0;
  c.out_dir = slosh::test::scratch_dir("harmonic");
  const auto s = run_simulation(c);
  const auto rows = slosh::test::read_csv_rows(s.probes_csv);
  double sxy = 0, sxx = 0, syy = 0, sx = 0, sy = 0, pk_sph = 0, pk_lin = 0;
  const double n = static_cast<double>(rows.size());
  for (const auto& r : rows) {
    const double x = 0.5 * (r[2] - r[3]);  // antisymmetric part: cancels the still-level probe bias
    const double y = modal_wall_eta(r[0], a0, 2 * kPi * f, L, D, c.gravity);
    sx += x, sy += y, sxy += x * y, sxx += x * x, syy += y * y;
    pk_sph = std::max(pk_sph, std::abs(x));
    pk_lin = std::max(pk_lin, std::abs(y));
  }
  const double corr = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  std::printf(
      "harmonic 2D: %zu liquid particles, %llu steps, f = %.4f Hz (f1 = %.4f Hz); correlation %.4f; "
      "peak %.5f m vs linear %.5f m (%+.1f %%)\n",
      s.particles.fluid, static_cast<unsigned long long>(s.steps), f, w1 / (2 * kPi), corr, pk_sph, pk_lin,
      100 * (pk_sph / pk_lin - 1));
  CHECK(corr >= 0.95);                           // solver.md 6.5
  CHECK(std::abs(pk_sph / pk_lin - 1) <= 0.10);  // solver.md 6.5
  std::filesystem::remove_all(c.out_dir);
}
