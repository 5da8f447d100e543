#pragma once
// The pair loop, written once (solver.md section 5): for_range visits the particles b of one contiguous
// range in blocks of kLanes, computes r_ab and the support mask, and hands each lane to an interaction
// "op" that accumulates into per-lane sums. The lanes are independent, so the compiler vectorises the lane
// loop without reassociating sums; lanes are combined in a fixed order (results independent of threads).
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "particles.hpp"
#include "slosh/solver/kernel.hpp"

namespace slosh::solver::detail {

/// Constants of one run derived from the configuration (solver.md section 1).
struct Params {
  double dx = 0.0, h = 0.0, mass = 0.0, rho0 = 1000.0, B = 0.0, gamma = 7.0, c0 = 0.0, g = 9.81;
  double rc2 = 0.0;        ///< (2h)^2
  double eta2 = 0.0;       ///< 0.01 h^2
  double alpha = 0.0;      ///< artificial viscosity (0 with laminar viscosity)
  double nu4 = 0.0;        ///< 4 nu (laminar viscosity, Lo & Shao 2002), 0 = off
  double delta_hc0 = 0.0;  ///< delta h c0 (Molteni & Colagrossi 2009), 0 = off
  double xsph = 0.0;
  double tensile = 0.0;  ///< 1 = Monaghan (2000) tensile correction on
  double inv_wdp = 0.0;  ///< 1 / W(dp), dp = h / 1.5
  double cfl = 0.2;
  bool local_c = true;
  bool symplectic = false;
  int shepard_every = 30;
  KernelKind kernel = KernelKind::CubicSpline;
};

/// Calls f(std::integral_constant<int, d>) for d = 0 .. D-1: the component loops of the pair math are
/// expanded at compile time (a run-time loop over d inside the lane loop stops the vectoriser).
template <int D, class F>
[[gnu::always_inline]] inline void for_dims(F&& f) {
  [&]<int... I>(std::integer_sequence<int, I...>) { (f(std::integral_constant<int, I>{}), ...); }
  (std::make_integer_sequence<int, D>{});
}

/// r_ab by component: c(d) for d = 0 .. D-1 (x, [y,] z).
template <int D>
struct Rab {
  double d0, d1, d2;
  template <class I>
  [[gnu::always_inline]] constexpr double operator[](I) const {
    if constexpr (I::value == 0)
      return d0;
    else if constexpr (I::value == D - 1)
      return d2;
    else
      return d1;
  }
};

/// Visits b in [b0, b1): a cheap first pass computes r_ab for every candidate and compacts those inside the
/// support (r < 2h) into a small buffer; the second pass hands them, kLanes at a time, to the interaction
/// "op", which accumulates into per-lane sums `acc` (a separate object from the read-only op, so loads from
/// the op are hoisted). Compacting first means the full pair physics runs only on real neighbours (about 1
/// candidate in 6 with cells of side 2h) while both passes stay branch-free and vectorisable. The order of
/// the sums depends only on the particle order, never on the thread count.
template <int D, bool Moving, class Op, class Acc>
[[gnu::always_inline]] inline void for_range(const std::array<const double*, D>& xb, std::size_t b0,
                                             std::size_t b1, const Vec<D>& xa, double rc2, const Op& op,
                                             Acc& acc) {
  const double* __restrict x0 = xb[0];
  const double* __restrict x1 = xb[1];
  const double* __restrict x2 = xb[D - 1];
  const double xa0 = xa[0], xa1 = xa[1], xa2 = xa[D - 1];
  constexpr std::size_t kChunk = 128;
  for (std::size_t c0 = b0; c0 < b1; c0 += kChunk) {
    const std::size_t c1 = c0 + kChunk < b1 ? c0 + kChunk : b1;
    std::size_t idx[kChunk];
    double e0[kChunk], e1[kChunk], e2[kChunk], rr[kChunk];
    std::size_t n = 0;
    for (std::size_t b = c0; b < c1; ++b) {
      // r_ab as three scalars; in 2D the middle component is unused.
      const double d0 = xa0 - x0[b];
      const double d1 = D == 3 ? xa1 - x1[b] : 0.0;
      const double d2 = xa2 - x2[b];
      const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
      idx[n] = b, e0[n] = d0, e1[n] = d1, e2[n] = d2, rr[n] = r2;
      n += r2 < rc2 ? 1 : 0;
    }
    if (n == 0) continue;
    for (std::size_t k = 0; k < n; k += kLanes) {
#ifdef SLOSH_OMP_SIMD
#pragma omp simd
#endif
      for (std::size_t j = 0; j < kLanes; ++j) {
        // Lanes past n repeat the first neighbour with a zero mask (finite values, no contribution).
        const bool in = k + j < n;
        const std::size_t i = in ? k + j : 0;
        op.template lane<Moving>(acc, j, idx[i], in, Rab<D>{e0[i], e1[i], e2[i]}, rr[i]);
      }
    }
  }
}

template <int D>
struct Source {  ///< read-only view of the particles b
  std::array<const double*, D> x{}, v{};
  const double *rho = nullptr, *pr = nullptr, *cs = nullptr;
};

template <int D>
inline Source<D> source(const Fluid<D>& f) {
  Source<D> s;
  for (int d = 0; d < D; ++d) s.x[d] = f.x[d].data(), s.v[d] = f.v[d].data();
  s.rho = f.rho.data(), s.pr = f.pr.data(), s.cs = f.cs.data();
  return s;
}
template <int D>
inline Source<D> source(const Boundary<D>& bd) {
  Source<D> s;
  for (int d = 0; d < D; ++d) s.x[d] = bd.x[d].data(), s.v[d] = nullptr;
  s.rho = bd.rho.data(), s.pr = bd.pr.data(), s.cs = bd.cs.data();
  return s;
}

/// Tensile term R of Monaghan (2000) from pr = P/rho^2 (solver.md: 0.01 P/rho^2 if P > 0, else 0.2
/// |P|/rho^2).
inline double tensile_r(double pr) { return pr > 0.0 ? 0.01 * pr : -0.2 * pr; }

/// Rates of particle a (liquid, or boundary with va = 0): continuity, momentum, XSPH, thermal energy and the
/// viscous time-step term, from neighbours b (liquid if Moving, else boundary at rest).
template <int D, KernelKind K>
struct RateOp {
  Params p;
  Kernel<D> ker;
  Source<D> src;
  Vec<D> va{};
  double rhoa = 0.0, pra = 0.0, csa = 0.0, ra = 0.0;
  double diffuse = 0.0;  ///< delta h c0 for liquid-liquid pairs, 0 otherwise
  struct Acc {
    double acc[D][kLanes] = {}, xs[D][kLanes] = {}, cont[kLanes] = {}, de[kLanes] = {}, mu[kLanes] = {};
  };

  template <bool Moving>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t b, bool in, const Rab<D> dr,
                                          double r2) const {
    const double r = std::sqrt(r2);
    const double F = ker.template f_in<K>(r);
    const double W = ker.template w_in<K>(r);
    double dv[D];
    double vr = 0.0;
    for_dims<D>([&](auto d) {
      dv[d] = Moving ? va[d] - src.v[d][b] : va[d];
      vr += dv[d] * dr[d];
    });
    const double rb = src.rho[b], prb = src.pr[b];
    const double rbar = 0.5 * (rhoa + rb);
    const double m = in ? p.mass : 0.0;
    const double muab = p.h * vr / (r2 + p.eta2);
    const double pi_raw = -p.alpha * 0.5 * (csa + src.cs[b]) * muab / rbar;
    const double pi = vr < 0.0 ? pi_raw : 0.0;
    const double fw = W * p.inv_wdp, f2 = fw * fw;
    const double tens = p.tensile * f2 * f2 * (ra + tensile_r(prb));
    const double pp = pra + prb;
    const double mF = m * F;
    const double coef = mF * (pp + pi + tens);
    const double lam = p.nu4 * mF * r2 / ((rhoa + rb) * (r2 + p.eta2));
    for_dims<D>([&](auto d) {
      s.acc[d][j] += -coef * dr[d] + lam * dv[d];
      s.xs[d][j] -= m * dv[d] * W / rbar;
    });
    s.cont[j] += mF * vr + (Moving ? diffuse * 2.0 * (rhoa - rb) * mF / rb : 0.0);
    s.de[j] += 0.5 * mF * (pp + pi) * vr;
    const double amu = in ? std::abs(muab) : 0.0;
    s.mu[j] = s.mu[j] > amu ? s.mu[j] : amu;
  }
};

/// Shepard sums (self included): num = sum m W, den = sum (m/rho) W.
template <int D, KernelKind K>
struct ShepardOp {
  Params p;
  Kernel<D> ker;
  Source<D> src;
  struct Acc {
    double num[kLanes] = {}, den[kLanes] = {};
  };
  template <bool Moving>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t b, bool in, const Rab<D>&,
                                          double r2) const {
    const double W = in ? ker.template w_in<K>(std::sqrt(r2)) * p.mass : 0.0;
    s.num[j] += W;
    s.den[j] += W / src.rho[b];
  }
};

/// Kernel interpolation at a point from liquid particles: vol = sum (m/rho) W, pv = sum (m/rho) W P.
template <int D, KernelKind K>
struct InterpOp {
  Params p;
  Kernel<D> ker;
  Source<D> src;
  struct Acc {
    double vol[kLanes] = {}, pv[kLanes] = {};
  };
  template <bool Moving>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t b, bool in, const Rab<D>&,
                                          double r2) const {
    const double rb = src.rho[b];
    const double vw = in ? ker.template w_in<K>(std::sqrt(r2)) * p.mass / rb : 0.0;
    s.vol[j] += vw;
    s.pv[j] += vw * src.pr[b] * rb * rb;
  }
};

/// Force of the liquid particles b on boundary particle a (the momentum equation's pair force with the
/// opposite sign, so the probe is momentum-consistent): f = sum m_a m_b (pp + Pi + T) grad_b W ...
template <int D, KernelKind K>
struct ForceOp {
  Params p;
  Kernel<D> ker;
  Source<D> src;
  double rhoa = 0.0, pra = 0.0, csa = 0.0, ra = 0.0;
  struct Acc {
    double force[D][kLanes] = {};
  };
  template <bool Moving>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t b, bool in, const Rab<D> dr,
                                          double r2) const {
    // e = r_b - r_a (liquid minus boundary); the liquid's velocity relative to the wall is v_b.
    const double r = std::sqrt(r2);
    const double F = ker.template f_in<K>(r);
    const double W = ker.template w_in<K>(r);
    double vr = 0.0;
    for_dims<D>([&](auto d) { vr -= src.v[d][b] * dr[d]; });
    const double rb = src.rho[b], prb = src.pr[b];
    const double muab = p.h * vr / (r2 + p.eta2);
    const double pi = vr < 0.0 ? -p.alpha * 0.5 * (csa + src.cs[b]) * muab / (0.5 * (rhoa + rb)) : 0.0;
    const double fw = W * p.inv_wdp, f2 = fw * fw;
    const double tens = p.tensile * f2 * f2 * (ra + tensile_r(prb));
    const double m2F = in ? p.mass * p.mass * F : 0.0;
    const double coef = m2F * (pra + prb + pi + tens);
    const double lam = p.nu4 * m2F * r2 / ((rhoa + rb) * (r2 + p.eta2));
    // Liquid acceleration term: -coef e + lam v_b; the wall gets minus the liquid's force.
    for_dims<D>([&](auto d) { s.force[d][j] += -coef * dr[d] - lam * src.v[d][b]; });
  }
};

/// Number of pairs closer than 2h (for the benchmark).
struct CountOp {
  struct Acc {
    std::size_t n[kLanes] = {};
  };
  template <bool Moving, class V>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t, bool in, const V&,
                                          double r2) const {
    s.n[j] += (in && r2 > 0.0) ? 1 : 0;
  }
};

/// Sum of lane values in lane order.
inline double lane_sum(const double* v) {
  double s = 0.0;
  for (std::size_t j = 0; j < kLanes; ++j) s += v[j];
  return s;
}

}  // namespace slosh::solver::detail
