// The accurate formulation's 3D smoothing length and its relaxed initial packing (docs/solver.md section 8).
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "probe_io.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph.hpp"

using namespace slosh::solver;

namespace {

/// The smallest eigenvalue, over wave vectors k in [0, pi/dx]^3, of the transverse part of
/// T(k) = m sum_r H(r) (1 - cos k.r) on the simple cubic lattice of spacing dx (rho = 1), with H the Hessian
/// of W. Linearised about the lattice under a uniform pressure P, the pressure term P_a/rho_a^2 +
/// P_b/rho_b^2 gives omega^2 e = Q' (G.e) G + 2 (P/rho^2) T(k) e, G = m sum_r grad W sin(k.r) (Morris
/// 1996, J. Comput. Phys. 125:1); the acoustic part Q' ~ c0^2 holds the modes along G, so the lattice is
/// stable under compression (P > 0) where T is positive on the plane normal to G. Units 1/dx^2.
double lattice_transverse_min(double h_over_dx, int nk) {
  const Kernel<3> ker(KernelKind::WendlandC2, h_over_dx);
  const int n = static_cast<int>(std::ceil(2.0 * h_over_dx));
  std::vector<Eigen::Vector3d> rs;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const Eigen::Vector3d r(i, j, k);
        if (r.norm() > 0.0 && r.norm() < 2.0 * h_over_dx) rs.push_back(r);
      }
  // W'(r) = F r; W'' by a central difference of W' (step 1e-5 dx, error ~1e-10 of W'').
  auto dw = [&](double r) { return ker.f(r) * r; };
  std::vector<Eigen::Matrix3d> H;
  std::vector<Eigen::Vector3d> gradw;
  for (const auto& r : rs) {
    const double q = r.norm(), e = 1e-5;
    const Eigen::Vector3d u = r / q;
    const double d1 = dw(q), d2 = (dw(q + e) - dw(q - e)) / (2.0 * e);
    H.push_back(d2 * u * u.transpose() + d1 / q * (Eigen::Matrix3d::Identity() - u * u.transpose()));
    gradw.push_back(d1 * u);
  }
  double worst = 1e300;
  for (int a = 0; a < nk; ++a)
    for (int b = 0; b < nk; ++b)
      for (int c = 0; c < nk; ++c) {
        const Eigen::Vector3d kv = M_PI / (nk - 1) * Eigen::Vector3d(a, b, c);
        if (kv.norm() == 0.0) continue;
        Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
        Eigen::Vector3d G = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < rs.size(); ++i) {
          T += (1.0 - std::cos(kv.dot(rs[i]))) * H[i];
          G += std::sin(kv.dot(rs[i])) * gradw[i];
        }
        Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
        if (G.norm() > 1e-9) P -= G.normalized() * G.normalized().transpose();
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(P * T * P).eigenvalues();
        // With G removed one eigenvalue is 0 by construction: the two others are the transverse modes.
        const double lo = G.norm() > 1e-9 ? (std::abs(ev[0]) < std::abs(ev[1]) ? ev[1] : ev[0]) : ev[0];
        worst = std::min(worst, std::min(lo, G.norm() > 1e-9 ? ev[2] : lo));
      }
  return worst;
}

SimulationConfig rest_tank(const std::string& packing) {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=1,B=0.8,H=0.8");
  c.fill = 0.4;
  c.dx = 0.1;
  c.formulation = "accurate";
  apply_formulation(c, [](std::string_view) { return false; });
  c.packing = packing;
  c.validate();
  return c;
}

/// Largest liquid speed over `steps` time steps from the state at t = 0, m/s.
double max_speed(detail::Sim<3>& s, int steps) {
  double vmax = 0.0;
  for (int k = 0; k < steps; ++k) {
    s.advance(s.dt, 0.0, 0.0);
    s.dt = s.cfl_dt();
    for (std::size_t i = 0; i < s.f.n; ++i)
      vmax = std::max(
          vmax, std::sqrt(s.f.v[0][i] * s.f.v[0][i] + s.f.v[1][i] * s.f.v[1][i] + s.f.v[2][i] * s.f.v[2][i]));
  }
  return vmax;
}

}  // namespace

TEST_CASE("packing: the accurate 3D h lies where the simple cubic lattice is stable under compression") {
  SimulationConfig c;
  c.formulation = "accurate";
  apply_formulation(c, [](std::string_view) { return false; });
  const double h = c.smoothing_length() / c.dx;
  CHECK(h == doctest::Approx(1.46).epsilon(1e-3));
  // Stable: no negative transverse eigenvalue beyond the k -> 0 round-off (the eigenvalues there are
  // ~1e-5, the round-off of the sums ~1e-12). The paper's h = 1.59 dx: -0.019 (growth rate
  // sqrt(2 (P/rho) 0.019)/dx = 3.7/s at P = rho g 0.35 m, dx = 0.1 m), the window's ends 1.39 and 1.462.
  CHECK(lattice_transverse_min(h, 21) > -1e-9);
  CHECK(lattice_transverse_min(0.92 * std::sqrt(3.0), 21) < -0.01);
  CHECK(lattice_transverse_min(1.38, 21) < -1e-3);
  CHECK(lattice_transverse_min(1.47, 21) < -1e-5);
}

TEST_CASE("packing: relaxed, the forces balance at t = 0 and a still tank stays still") {
  const SimulationConfig c = rest_tank("relaxed");
  detail::Sim<3> lattice(rest_tank("lattice")), relaxed(c);
  const double mass = relaxed.p.mass * static_cast<double>(relaxed.f.n);
  relaxed.relax();
  CAPTURE(relaxed.relaxation.iterations);
  CAPTURE(relaxed.relaxation.residual);
  REQUIRE(relaxed.relaxation.applied);
  CHECK(relaxed.relaxation.converged);
  CHECK(relaxed.relaxation.iterations < detail::kRelaxMaxIterations);
  CHECK(relaxed.p.mass * static_cast<double>(relaxed.f.n) == mass);
  // The state at t = 0: at rest, hydrostatic densities of the new heights, no particle outside the tank.
  for (std::size_t i = 0; i < relaxed.f.n; ++i) {
    CHECK(relaxed.f.v[2][i] == 0.0);
    CHECK(relaxed.f.rho[i] == relaxed.hydrostatic_rho(c.fill - relaxed.f.x[2][i]));
    CHECK(relaxed.f.x[2][i] > 0.0);
    CHECK(std::abs(relaxed.f.x[0][i]) < relaxed.model.half_x);
  }
  relaxed.equation_of_state();
  CHECK(relaxed.evaluate(0.0).max_acc <= detail::kRelaxTolerance * c.gravity);
  // docs/solver.md section 8: a still tank moves at less than 1e-3 sqrt(gD). From the lattice the free
  // surface's imbalance sets it moving at several times that within the first second.
  const double bound = 1e-3 * std::sqrt(c.gravity * c.fill);
  const double v_relaxed = max_speed(relaxed, 1000), v_lattice = max_speed(lattice, 1000);
  CAPTURE(v_relaxed);
  CAPTURE(v_lattice);
  CHECK(relaxed.t > 0.5);
  CHECK(v_relaxed < bound);
  CHECK(v_lattice > 3.0 * bound);
}

TEST_CASE("packing: a relaxed run is the same on 1 and 2 threads, and resumed from its checkpoint") {
  auto cfg = [](const std::string& name, int threads) {
    SimulationConfig c = rest_tank("relaxed");
    c.duration = 0.06, c.output_dt = 0.005, c.checkpoint_minutes = 0, c.threads = threads;
    c.out_dir = slosh::test::scratch_dir(name);
    return c;
  };
  const auto s1 = run_simulation(cfg("relax-t1", 1)), s2 = run_simulation(cfg("relax-t2", 2));
  CHECK(slosh::test::file_bytes(s1.probes_csv) == slosh::test::file_bytes(s2.probes_csv));
  CHECK(slosh::test::file_bytes(s1.health_csv) == slosh::test::file_bytes(s2.health_csv));
  auto part = cfg("relax-part", 2);
  std::atomic<bool> cancel{false};
  const auto si = run_simulation(
      part, [&](const Progress& p) { cancel = p.steps == s1.steps / 2; }, &cancel);
  REQUIRE(si.status == RunStatus::Interrupted);
  part.resume = true;
  const auto sr = run_simulation(part);
  CHECK(sr.steps == s1.steps);
  CHECK(slosh::test::file_bytes(s1.probes_csv) == slosh::test::file_bytes(sr.probes_csv));
  auto packing = [](const RunSummary& s) {
    return nlohmann::json::parse(std::ifstream(s.run_json)).at("packing");
  };
  CHECK(packing(s1).at("relaxed") == true);
  CHECK(packing(s1).at("converged") == true);
  CHECK(packing(sr) == packing(s1));  // the record survives the checkpoint
  for (const auto* s : {&s1, &s2, &sr}) std::filesystem::remove_all(s->run_json.parent_path());
}
