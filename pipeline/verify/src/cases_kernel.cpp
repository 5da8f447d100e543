// Kernel case (docs/solver.md §6 test 1) in the harness: the solver's own kernels, at the paper's coefh on
// the initial lattice, against the continuous identities they must satisfy. A wrong normalisation of W or of
// its gradient (say sigma off by 10 %) fails here by that much, where the dynamic cases see it only through a
// percent or two of period (measured: +10 % on the 2D cubic spline moved the 2D decay period from -1.9 % to
// -2.7 %).
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "slosh/solver/kernel.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

struct LatticeSums {
  double w = 0;       ///< sum_b V_b W_ab (self included): 1
  double moment = 0;  ///< -sum_b V_b x_ab^2 F_ab: 1 (the gradient's first moment, int x d(W)/dx dV = -1)
  double grad = 0;    ///< |sum_b V_b grad_a W_ab|: 0 by symmetry of a full neighbourhood
};

/// Sums over the lattice points b within 2h of a lattice point a, V_b = dx^D (dx = 1).
template <int D>
LatticeSums lattice_sums(const solver::Kernel<D>& k) {
  LatticeSums s;
  const int n = static_cast<int>(std::ceil(k.support())) + 1;
  std::array<double, D> g{};
  const int nz = D == 3 ? n : 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int l = -nz; l <= nz; ++l) {
        const double r = std::sqrt(double(i * i + j * j + l * l));
        if (r >= k.support()) continue;
        const double F = k.f(r);
        s.w += k.w(r);
        s.moment -= i * i * F;
        g[0] += i * F, g[1] += j * F;
        if constexpr (D == 3) g[2] += l * F;
      }
  for (double v : g) s.grad += v * v;
  s.grad = std::sqrt(s.grad);
  return s;
}

/// Test 1 at the paper's coefh = 0.92 (h = 0.92 sqrt(D) dx); Wendland C2 in 2D at coefh 1.0, where it is
/// used (DualSPHysics: 1.0-1.2): at 0.92 (h = 1.30 dx) its lattice sum is 1.010, the lattice quadrature and
/// not the kernel (tests/solver/test_kernel.cpp does the same). The gradient's first moment at h = 3 dx,
/// where the lattice quadrature error is below 0.1 % for both kernels (at 1.3 dx it is 1-2.6 %): 0.5 % then
/// isolates the kernel's constants.
template <int D>
void kernel_rows(solver::KernelKind kind, const char* name, double coefh, CaseOutput& out, plot::Panel& p) {
  const double h = coefh * std::sqrt(double(D));  // dx = 1
  const solver::Kernel<D> k(kind, h);
  const auto s = lattice_sums(k);
  const std::string tag = fmt::format("{} {}D, h = {:.2f} dx", name, D, h);
  const std::string src = "docs/solver.md §6 test 1 (1 % on the lattice interior)";
  out.rows.push_back(rel_row(tag + ": sum V W", s.w, 1.0, 0.01, "", src));
  out.rows.push_back(abs_row(tag + ": |sum V grad W| (full neighbourhood)", s.grad, 0.0, 1e-12, "",
                             "docs/solver.md §6 test 1 (zero gradient sum; round-off bound)"));
  out.rows.push_back(abs_row(tag + ": W at 2h", k.w(k.support()), 0.0, 0.0, "",
                             "docs/solver.md §6 test 1 (compact support)"));
  const solver::Kernel<D> wide(kind, 3.0);
  out.rows.push_back(rel_row(fmt::format("{} {}D, h = 3 dx: -sum V x^2 F (gradient first moment)", name, D),
                             lattice_sums(wide).moment, 1.0, 0.005, "",
                             "int x dW/dx dV = -1; lattice quadrature < 0.1 % at h = 3 dx (measured)"));
  std::vector<double> q, w;
  for (int i = 0; i <= 100; ++i) q.push_back(0.021 * i), w.push_back(k.w(q.back() * h) * std::pow(h, D));
  p.series.push_back(sph::series(fmt::format("{} {}D", name, D), q, w));
}

CaseOutput run_kernels(const CaseEnv&) {
  CaseOutput out;
  auto& fig = out.figure.emplace();
  fig.title = "Kernels: h^D W(q h)";
  auto& p = fig.panels.emplace_back();
  p.xlabel = "q = r / h", p.ylabel = "h^D W";
  using solver::KernelKind;
  kernel_rows<2>(KernelKind::CubicSpline, "cubic-spline", 0.92, out, p);
  kernel_rows<3>(KernelKind::CubicSpline, "cubic-spline", 0.92, out, p);
  kernel_rows<2>(KernelKind::WendlandC2, "wendland-c2", 1.0, out, p);
  kernel_rows<3>(KernelKind::WendlandC2, "wendland-c2", 0.92, out, p);
  out.settings = {{"coefh", "0.92 (Wendland C2 2D: 1.0)"}, {"lattice", "unit spacing, all points within 2h"}};
  return out;
}

}  // namespace

std::vector<Case> sph_kernel_cases(Level) {
  Case c;
  c.id = "sph.kernel";
  c.group = "sph";
  c.title = "Kernels on the initial lattice: normalisation, gradient moment, zero gradient sum, support";
  c.run = run_kernels;
  return {c};
}

}  // namespace slosh::pipeline::verify
