// The linear stability of the simple and face-centred cubic lattices under compression (docs/solver.md
// section 8).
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

/// The smallest eigenvalue, over wave vectors k, of the transverse part of T(k) = m sum_r H(r) (1 - cos k.r)
/// on the Bravais lattice with primitive vectors the columns of A (one particle per dx^3, rho = 1), with H
/// the Hessian of W. Linearised about the lattice under a uniform pressure P, the pressure term P_a/rho_a^2 +
/// P_b/rho_b^2 gives omega^2 e = Q' (G.e) G + 2 (P/rho^2) T(k) e, G = m sum_r grad W sin(k.r) (Morris
/// 1996, J. Comput. Phys. 125:1); the acoustic part Q' ~ c0^2 holds the modes along G, so the lattice is
/// stable under compression (P > 0) where T is positive on the plane normal to G. k runs over the nk^3
/// points s / nk (s integer) of the reciprocal cell, which holds k = pi/dx on the cubic axes for even nk;
/// `octant` keeps s <= nk/2, enough where the reciprocal vectors are orthogonal mirror directions of the
/// lattice (simple cubic: the eigenvalues are even in each component of k). Units 1/dx^2.
double transverse_min(double h_over_dx, const Eigen::Matrix3d& A, int nk, bool octant = false) {
  const Kernel<3> ker(KernelKind::WendlandC2, h_over_dx);
  const int n = static_cast<int>(std::ceil(2.0 * h_over_dx)) + 2;
  std::vector<Eigen::Vector3d> rs;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const Eigen::Vector3d r = A * Eigen::Vector3d(i, j, k);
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
  const Eigen::Matrix3d B = 2.0 * M_PI * A.inverse().transpose();  // reciprocal vectors as columns
  const int top = octant ? nk / 2 : nk - 1;
  double worst = 1e300;
  for (int a = 0; a <= top; ++a)
    for (int b = 0; b <= top; ++b)
      for (int c = 0; c <= top; ++c) {
        const Eigen::Vector3d kv = B * Eigen::Vector3d(a, b, c) / nk;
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

/// The simple cubic lattice of spacing dx, and the face-centred cubic one of the same particle volume
/// (cube edge 4^(1/3) dx).
const Eigen::Matrix3d kSimpleCubic = Eigen::Matrix3d::Identity();
Eigen::Matrix3d face_centred() {
  Eigen::Matrix3d A;
  A << 0, 1, 1, 1, 0, 1, 1, 1, 0;
  return 0.5 * std::cbrt(4.0) * A;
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
  CHECK(transverse_min(h_set, kSimpleCubic, 40, true) < -0.01);
  for (double h : {1.40, 1.43, 1.46}) {
    CAPTURE(h);
    CHECK(transverse_min(h, kSimpleCubic, 40, true) > -1e-9);
  }
  CHECK(transverse_min(1.38, kSimpleCubic, 40, true) < -1e-3);
  CHECK(transverse_min(1.47, kSimpleCubic, 40, true) < -1e-5);
}

TEST_CASE("packing: the face-centred cubic lattice is stable under compression at h = 1.63-1.65 dx") {
  // Where the relaxed packing converged with wall_occupancy "full" (1.65 dx); at the set's 1.59 dx it is
  // unstable too (-0.0058; there the relaxation converges only with the wall occupancy), and again at 1.70
  // dx.
  for (double h : {1.63, 1.64, 1.65}) {
    CAPTURE(h);
    CHECK(transverse_min(h, face_centred(), 20) > -1e-9);
  }
  CHECK(transverse_min(1.59, face_centred(), 20) < -1e-3);
  CHECK(transverse_min(1.70, face_centred(), 20) < -1e-4);
}
