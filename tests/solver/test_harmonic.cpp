// docs/solver.md section 6, test 5: small-amplitude harmonic base motion away from resonance; the wall
// elevation against the linear modal solution (docs/analytic.md 2.2: eta(x) = sum_n c_n sin(k_n x) omega_n^2
// D_n / g, modes n = 1, 3, ..., 39, each D_n'' + omega_n^2 D_n = -a_g(t), undamped, from rest): correlation
// >= 0.95 and peak within 10 % over the first 10 s. The modal solution is integrated here (RK4, 1 ms),
// independently of the solver, and evaluated on the probe line where the solver measures eta (2h inside the
// wall, below).
//
// Case: 2D L = 0.6 m, D = 0.4 m (the paper's D/L = 0.67), dx = 0.02 m (L/dx = 30, for the budget: about 90 s
// single-threaded Release), forcing at half the first natural frequency, a0 = 0.03 g (wall amplitude about
// 10 mm = 0.5 dx; the earlier 0.01 g gave 4 mm, below the probe's resolution at this dx).
//
// Three stated choices, each measured (same case, 10 s; correlation / peak error):
// 1. Ramped start. The undamped solution from rest keeps a free first-mode vibration of amplitude
//    (Omega/omega_1) x the forced one for ever, while the SPH liquid damps it (free decay at L/dx = 30:
//    zeta 0.05-0.14). That alone caps the correlation near 1/sqrt(1 + 0.5^2) = 0.89 and costs up to a third
//    of the peak whatever the solver does (the plain start gave 0.85 / -47 % at L/dx = 20). A (1 - cos) ramp
//    of the amplitude over 1.5 forcing periods (= 3 natural periods) leaves no free vibration in the linear
//    solution (< 5 % of the forced one for a natural frequency within +-8 %), so the test compares the forced
//    response, which damping of this size changes by < 1 % in amplitude at Omega = 0.5 omega_1. The ramp is
//    part of a_g(t), given to both the solver (as a sampled record) and the modal solution.
// 2. Probe lines 2h inside the walls (SimulationConfig::probe_inset), not the default h: with dynamic
//    boundaries the liquid column next to a wall is nearly pinned and a line at h reads 25-40 % low
//    (ramped case, alpha = 0.01 + delta: 0.973 / -34 % at h, 0.998 / -9 % at 2h). The modal solution is
//    evaluated on the same line.
// 3. delta-SPH (delta = 0.1) with alpha = 0.01 instead of the paper's alpha = 0.1 (docs/solver.md 1 allows it
// for
//    coarse runs): at L/dx = 30 the paper's alpha gives a Stokes layer of about 8 cm on each wall (nu =
//    alpha h c0 / 8) and reads 0.970 / -15 % at 2h.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// a_g(t) = ramp(t) a0 sin(Omega t), ramp = (1 - cos(pi t / Tr)) / 2 for t < Tr, then 1.
double ramped(double t, double a0, double Om, double Tr) {
  const double r = t < Tr ? 0.5 * (1.0 - std::cos(kPi * t / Tr)) : 1.0;
  return r * a0 * std::sin(Om * t);
}

/// Linear modal wall elevation at x (docs/analytic.md 2.2) for the sampled a_g, at the sample times.
std::vector<double> modal_eta(const slosh::TimeSeries& ag, double x, double L, double D, double g) {
  std::vector<double> eta(ag.size(), 0.0);
  for (int n = 1; n < 40; n += 2) {
    const double k = n * kPi / L, w2 = g * k * std::tanh(k * D);
    const double c = ((n - 1) / 2 % 2 == 0 ? 1.0 : -1.0) * 4 * L / (n * n * kPi * kPi);
    const double shape = c * std::sin(k * x) * w2 / g;
    double d = 0, v = 0;  // D_n'' = -w2 D_n - a_g(t), RK4 with a_g linear between samples
    const double h = ag.dt;
    for (std::size_t i = 0; i < ag.size(); ++i) {
      eta[i] += shape * d;
      const double t = ag.time(i);
      auto acc = [&](double tt, double dd) { return -w2 * dd - ag.at(tt); };
      const double k1x = v, k1v = acc(t, d);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(t + 0.5 * h, d + 0.5 * h * k1x);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(t + 0.5 * h, d + 0.5 * h * k2x);
      const double k4x = v + h * k3v, k4v = acc(t + h, d + h * k3x);
      d += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  return eta;
}
}  // namespace

TEST_CASE("harmonic: 2D wall elevation vs the linear modal solution, 10 s, off resonance") {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.6");
  c.fill = 0.4;
  c.dx = 0.02;
  c.alpha = 0.01;  // choice 3
  c.delta = 0.1;
  c.threads = 1;  // the run time above is single-threaded; results do not depend on it
  c.probe_inset = 2 * c.smoothing_length();  // choice 2
  const double L = std::round(c.tank.length / c.dx) * c.dx, D = std::round(c.fill / c.dx) * c.dx;
  const double k1 = kPi / L, w1 = std::sqrt(c.gravity * k1 * std::tanh(k1 * D));
  const double Om = 0.5 * w1, a0 = 0.03 * c.gravity, Tr = 1.5 * 2 * kPi / Om;  // choice 1
  slosh::TimeSeries ag;
  ag.dt = 0.001;
  for (int i = 0; i <= 10500; ++i) ag.values.push_back(ramped(i * ag.dt, a0, Om, Tr));
  c.excitation = Excitation::from_record(ag, "ramped harmonic a0 = 0.03 g, f = f1/2");
  c.duration = 10.0;
  c.output_dt = 0.01;
  c.checkpoint_minutes = 0;
  c.pressure_series_dt = 0;
  c.out_dir = slosh::test::scratch_dir("harmonic");
  const auto s = run_simulation(c);
  const auto p = slosh::pipeline::analysis::read_probes(s.probes_csv);
  const double x_probe = 0.5 * L - c.probe_inset;  // the solver's probe line
  const auto lin = modal_eta(ag, x_probe, L, D, c.gravity);
  // The antisymmetric part of the wall elevation cancels the still-level probe bias.
  const auto x = slosh::pipeline::analysis::antisymmetric(p);
  std::vector<double> y;
  double pk_sph = 0, pk_lin = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    y.push_back(lin.at(static_cast<std::size_t>(std::lround(p.t[k] / ag.dt))));
    pk_sph = std::max(pk_sph, std::abs(x[k]));
    pk_lin = std::max(pk_lin, std::abs(y.back()));
  }
  const double corr = slosh::pipeline::analysis::pearson(x, y);
  std::printf(
      "harmonic 2D: %zu liquid particles, L/dx = %.0f, %llu steps; f = %.4f Hz (f1 = %.4f Hz), a0 = 0.03 g "
      "ramped over %.2f s; correlation %.4f (>= 0.95); peak %.5f m vs linear %.5f m (%+.1f %%, within 10 "
      "%%)\n",
      s.particles.fluid, L / c.dx, static_cast<unsigned long long>(s.steps), Om / (2 * kPi), w1 / (2 * kPi),
      Tr, corr, pk_sph, pk_lin, 100 * (pk_sph / pk_lin - 1));
  CHECK(corr >= 0.95);                           // docs/solver.md 6.5
  CHECK(std::abs(pk_sph / pk_lin - 1) <= 0.10);  // docs/solver.md 6.5
  std::filesystem::remove_all(c.out_dir);
}
