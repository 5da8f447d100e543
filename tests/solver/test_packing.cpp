// The linear stability of the simple cubic lattice under compression (docs/solver.md section 8).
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

}  // namespace

TEST_CASE("packing: the simple cubic lattice is stable under compression only for 1.39 <= h/dx <= 1.462") {
  // Stable: no negative transverse eigenvalue beyond the k -> 0 round-off (the eigenvalues there are ~1e-6,
  // the round-off of the sums ~1e-12). The accurate set's 3D h = 1.59 dx (coefh 0.92): -0.019, a growth rate
  // sqrt(2 (P/rho) 0.019)/dx = 3.7/s at P = rho g 0.35 m and dx = 0.1 m.
  SimulationConfig c;
  c.formulation = "accurate";
  apply_formulation(c, [](std::string_view) { return false; });
  const double h_set = c.smoothing_length() / c.dx;
  CHECK(lattice_transverse_min(h_set, 21) < -0.01);
  for (double h : {1.40, 1.43, 1.46}) {
    CAPTURE(h);
    CHECK(lattice_transverse_min(h, 21) > -1e-9);
  }
  CHECK(lattice_transverse_min(1.38, 21) < -1e-3);
  CHECK(lattice_transverse_min(1.47, 21) < -1e-5);
}
