#pragma once
// SPH smoothing kernels with support 2h (docs/solver.md section 1). Written for the pair loop: W(r) and
// F(r) = (dW/dr)/r, so that grad_a W_ab = r_ab F(|r_ab|). Both are branch-free selects so the compiler can
// vectorise the loop that calls them; outside the support both return 0.
#include <cmath>
#include <string>
#include <string_view>

#include "slosh/common/error.hpp"
#include "slosh/common/units.hpp"

namespace slosh::solver {

enum class KernelKind { CubicSpline, WendlandC2 };

/// "cubic-spline" | "wendland-c2"; anything else throws InputError naming `field`.
inline KernelKind parse_kernel(std::string_view name, std::string_view field = "kernel") {
  if (name == "cubic-spline") return KernelKind::CubicSpline;
  if (name == "wendland-c2") return KernelKind::WendlandC2;
  throw InputError(fmt::format("{}: unknown kernel '{}' (cubic-spline or wendland-c2)", field, name));
}

/// Kernel of dimension D (2 or 3) and smoothing length h.
template <int D>
struct Kernel {
  KernelKind kind = KernelKind::CubicSpline;
  double h = 1.0;
  double norm = 0.0;   ///< sigma / h^D
  double gnorm = 0.0;  ///< normalisation of F

  Kernel() = default;
  Kernel(KernelKind k, double h_) : kind(k), h(h_) {
    const double hd = D == 3 ? h * h * h : h * h;
    if (kind == KernelKind::CubicSpline) {
      // Monaghan & Lattanzio (1985): sigma = 1/pi (3D), 10/(7 pi) (2D).
      norm = (D == 3 ? 1.0 / kPi : 10.0 / (7.0 * kPi)) / hd;
    } else {
      // Wendland (1995) C2, support 2h: alpha_D = 21/(16 pi) (3D), 7/(4 pi) (2D).
      norm = (D == 3 ? 21.0 / (16.0 * kPi) : 7.0 / (4.0 * kPi)) / hd;
    }
    gnorm = norm / (h * h);
  }
  double support() const { return 2.0 * h; }

  /// W(r), r = |r_ab| >= 0.
  template <class T>
  T w(T r) const {
    return kind == KernelKind::CubicSpline ? w_k<KernelKind::CubicSpline>(r) : w_k<KernelKind::WendlandC2>(r);
  }
  /// F(r) = (dW/dr) / r (<= 0), finite at r = 0.
  template <class T>
  T f(T r) const {
    return kind == KernelKind::CubicSpline ? f_k<KernelKind::CubicSpline>(r) : f_k<KernelKind::WendlandC2>(r);
  }

  /// W and F for r < 2h only (no support test: the pair loop masks pairs outside the support itself, and a
  /// select fewer lets the lane loop vectorise).
  template <KernelKind K, class T>
  T w_in(T r) const {
    const T q = r * static_cast<T>(1.0 / h);
    if constexpr (K == KernelKind::CubicSpline) {
      const T t = T(2) - q;
      const T a = T(1) - T(1.5) * q * q + T(0.75) * q * q * q;
      const T b = T(0.25) * t * t * t;
      return static_cast<T>(norm) * (q < T(1) ? a : b);
    } else {
      const T t = T(1) - T(0.5) * q;
      return static_cast<T>(norm) * (t * t * t * t * (T(2) * q + T(1)));
    }
  }
  template <KernelKind K, class T>
  T f_in(T r) const {
    const T q = r * static_cast<T>(1.0 / h);
    if constexpr (K == KernelKind::CubicSpline) {
      const T t = T(2) - q;
      const T a = T(-3) + T(2.25) * q;
      const T b = T(-0.75) * t * t / (q + T(1e-12));
      return static_cast<T>(gnorm) * (q < T(1) ? a : b);
    } else {
      const T t = T(1) - T(0.5) * q;
      return static_cast<T>(gnorm) * (T(-5) * t * t * t);
    }
  }

  /// The same with the kind fixed at compile time (used by the pair loop).
  template <KernelKind K, class T>
  T w_k(T r) const {
    const T q = r * static_cast<T>(1.0 / h);
    if constexpr (K == KernelKind::CubicSpline) {
      const T a = T(1) - T(1.5) * q * q + T(0.75) * q * q * q;
      const T t = T(2) - q;
      const T b = T(0.25) * t * t * t;
      const T v = q < T(1) ? a : b;
      return q < T(2) ? static_cast<T>(norm) * v : T(0);
    } else {
      const T t = T(1) - T(0.5) * q;
      const T v = t * t * t * t * (T(2) * q + T(1));
      return q < T(2) ? static_cast<T>(norm) * v : T(0);
    }
  }
  template <KernelKind K, class T>
  T f_k(T r) const {
    const T q = r * static_cast<T>(1.0 / h);
    if constexpr (K == KernelKind::CubicSpline) {
      // dW/dr = norm/h (-3q + 2.25 q^2) for q < 1, -0.75 norm/h (2-q)^2 for 1 <= q < 2.
      const T a = T(-3) + T(2.25) * q;
      const T t = T(2) - q;
      const T qs = q > T(1e-6) ? q : T(1e-6);
      const T b = T(-0.75) * t * t / qs;
      const T v = q < T(1) ? a : b;
      return q < T(2) ? static_cast<T>(gnorm) * v : T(0);
    } else {
      // dW/dr = norm/h * (-5 q) (1 - q/2)^3.
      const T t = T(1) - T(0.5) * q;
      const T v = T(-5) * t * t * t;
      return q < T(2) ? static_cast<T>(gnorm) * v : T(0);
    }
  }
};

}  // namespace slosh::solver
