#pragma once
// The pair loop, written once (docs/solver.md section 5): for_range visits the particles b of one contiguous
// range in blocks of kLanes, computes r_ab and the support mask, and hands each lane to an interaction
// "op" that accumulates into per-lane sums. The lanes are independent, so the compiler vectorises the lane
// loop without reassociating sums; lanes are combined in a fixed order (results independent of threads).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif
#include <type_traits>
#include <utility>

#include "particles.hpp"
#include "slosh/solver/kernel.hpp"

namespace slosh::solver::detail {

/// How the float pair loop compacts the candidates inside the support into its neighbour list. All three give
/// the same list in the same order; the vector ones run only where the CPU has the instructions.
enum class Compaction { Portable, Avx2, Avx512 };

inline const char* to_string(Compaction c) {
  return c == Compaction::Avx512 ? "avx512" : c == Compaction::Avx2 ? "avx2" : "portable";
}

/// The best compaction this CPU runs.
inline Compaction best_compaction() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx512f")) return Compaction::Avx512;
  if (__builtin_cpu_supports("avx2")) return Compaction::Avx2;
#endif
  return Compaction::Portable;
}

/// Constants of one run derived from the configuration (docs/solver.md section 1).
struct Params {
  double dx = 0.0, h = 0.0, rho0 = 1000.0, B = 0.0, gamma = 7.0, c0 = 0.0, g = 9.81;
  double mass = 0.0;       ///< liquid particle mass, kg (kg/m in 2D)
  double mass_b = 0.0;     ///< boundary particle mass (equal to mass but for the cylinder's liquid rings)
  double rc2 = 0.0;        ///< (2h)^2
  double eta2 = 0.0;       ///< 0.01 h^2
  double alpha = 0.0;      ///< artificial viscosity (0 with laminar viscosity)
  double nu4 = 0.0;        ///< 4 nu (laminar viscosity, Lo & Shao 2002), 0 = off
  double wall_visc = 1.0;  ///< factor on alpha and nu4 for liquid-wall pairs
  double wall_z = 0.0;     ///< Adami walls: beta rho0 c0, the acoustic wall pressure per m/s of approach
  double delta_hc0 = 0.0;  ///< delta h c0 (Molteni & Colagrossi 2009), 0 = off
  double xsph = 0.0;
  double xsph_pair = 1.0;  ///< factor on a pair's XSPH term: 0 for liquid-wall pairs with free-slip walls
  /// Floor of a pair's pressure term P_a/rho_a^2 + P_b/rho_b^2: 0 for liquid-wall pairs with Adami walls (a
  /// wall pushes, never pulls), -inf otherwise.
  double pp_min = -std::numeric_limits<double>::infinity();
  double tensile = 0.0;  ///< 1 = Monaghan (2000) tensile correction on
  double inv_wdp = 0.0;  ///< 1 / W(dp), dp = h / 1.5
  double cfl = 0.2;
  bool local_c = true;
  bool symplectic = false;
  bool verlet = false;     ///< integrator "verlet" (verlet.cpp)
  bool adami = false;      ///< boundary "adami": wall pressures from the liquid each evaluation (walls.cpp)
  bool fourtakas = false;  ///< density diffusion minus its hydrostatic part (Fourtakas et al. 2019)
  Compaction compaction = Compaction::Portable;  ///< the float neighbour search's path (the CPU's best)
  int shepard_every = 30;
  KernelKind kernel = KernelKind::CubicSpline;
  /// The body force per unit mass in the tank frame at ground acceleration ag: (-a_g, [0,] -g), m/s^2
  /// (docs/solver.md, Excitation); the Adami wall pressure and the Fourtakas correction use it.
  template <int D>
  std::array<double, D> body_force(double ag) const {
    std::array<double, D> b{};
    b[0] = -ag, b[D - 1] = -g;
    return b;
  }
  /// The constants of a liquid-wall pair seen from the liquid particle: the viscosity scaled by wall_visc,
  /// the neighbour's mass the boundary's.
  Params wall_pairs() const {
    Params w = *this;
    w.alpha *= wall_visc, w.nu4 *= wall_visc;
    w.mass = mass_b;
    if (adami) w.xsph_pair = 0.0;  // free slip: no XSPH smoothing towards the wall's zero velocity
    // Liquid in tension (after a roof impact) would otherwise be pulled through the wall, whose own pressure
    // is floored at 0 (walls.cpp): a rigid wall can only push (docs/solver.md section 8).
    if (adami) w.pp_min = 0.0;
    return w;
  }
  /// The same pair seen from the boundary particle (its density rate; the force on it is mass_b times its
  /// pair terms): the neighbour's mass the liquid's.
  Params wall_pairs_from_wall() const {
    Params w = wall_pairs();
    w.mass = mass;
    return w;
  }
};

/// Calls f(std::integral_constant<int, d>) for d = 0 .. D-1: the component loops of the pair math are
/// expanded at compile time (a run-time loop over d inside the lane loop stops the vectoriser).
template <int D, class F>
[[gnu::always_inline]] inline void for_dims(F&& f) {
  [&]<int... I>(std::integer_sequence<int, I...>) { (f(std::integral_constant<int, I>{}), ...); }
  (std::make_integer_sequence<int, D>{});
}

/// r_ab by component: c(d) for d = 0 .. D-1 (x, [y,] z), in the op's arithmetic type T.
template <int D, class T = double>
struct Rab {
  T d0, d1, d2;
  template <class I>
  [[gnu::always_inline]] constexpr T operator[](I) const {
    if constexpr (I::value == 0)
      return d0;
    else if constexpr (I::value == D - 1)
      return d2;
    else
      return d1;
  }
};

/// The arithmetic type of an op's pair math: Op::Real if it declares one, else double.
template <class Op, class = void>
struct op_real {
  using type = double;
};
template <class Op>
struct op_real<Op, std::void_t<typename Op::Real>> {
  using type = typename Op::Real;
};

/// The neighbours of one particle inside the support, in candidate order: index, r_ab by component and r^2,
/// stored by collect() (so the physics reads them contiguously instead of gathering the positions again).
/// Filled in chunks of at most kChunk candidates; the owner flushes (applies the physics) before it could
/// overflow. The slack after kCap takes a chunk, the AVX-512 compress's 16-wide stores and the lane padding.
/// P is the type of the positions (double, or the pair loop's float mirror).
template <int D, class P>
struct NeighbourList {
  static constexpr std::size_t kChunk = 64;
  static constexpr std::size_t kCap = 448;
  static constexpr std::size_t kSize = kCap + kChunk + 16;
  std::uint32_t idx[kSize];
  P dr[D][kSize];  ///< r_a - r_b by component (x, [y,] z)
  P r2[kSize];
  std::size_t n = 0;
  bool room() const { return n + kChunk <= kCap; }
};

/// Appends the candidates b in [c0, c0 + m) (m <= kChunk) closer than sqrt(rc2) to xa. The distances are
/// computed in one vectorised pass, then compacted (a branch-free scalar pass).
template <int D, class P>
[[gnu::always_inline]] inline void collect(const std::array<const P*, D>& xb, std::size_t c0, std::size_t m,
                                           const std::array<P, D>& xa, P rc2, NeighbourList<D, P>& nl) {
  constexpr std::size_t kChunk = NeighbourList<D, P>::kChunk;
  P dr[D][kChunk], r2[kChunk];
  for (std::size_t j = 0; j < m; ++j) {
    P s = 0;
    for_dims<D>([&](auto d) {
      dr[d][j] = xa[d] - xb[d][c0 + j];
      s += dr[d][j] * dr[d][j];
    });
    r2[j] = s;
  }
  std::size_t n = nl.n;
  for (std::size_t j = 0; j < m; ++j) {
    nl.idx[n] = static_cast<std::uint32_t>(c0 + j);
    for_dims<D>([&](auto d) { nl.dr[d][n] = dr[d][j]; });
    nl.r2[n] = r2[j];
    n += r2[j] < rc2 ? 1 : 0;
  }
  nl.n = n;
}

#if defined(__x86_64__) && defined(__GNUC__)
/// collect() for float positions with AVX-512: distances and compaction 16 candidates at a time
/// (vpcompressd/vcompressps into registers, then plain stores), same result and order as the generic
/// version. Called only where the CPU has AVX-512F.
template <int D>
__attribute__((target("avx512f"))) inline void collect_avx512(const std::array<const float*, D>& xb,
                                                              std::size_t c0, std::size_t m,
                                                              const std::array<float, D>& xa, float rc2,
                                                              NeighbourList<D, float>& nl) {
  const __m512 lim = _mm512_set1_ps(rc2);
  const __m512i iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
  std::size_t n = nl.n;
  for (std::size_t k = 0; k < m; k += 16) {
    const __mmask16 live = m - k >= 16 ? __mmask16(0xFFFF) : __mmask16((1u << (m - k)) - 1u);
    const std::size_t b = c0 + k;
    __m512 dr[D];
    __m512 r2 = _mm512_setzero_ps();
    for (int d = 0; d < D; ++d) {
      dr[d] = _mm512_sub_ps(_mm512_set1_ps(xa[d]), _mm512_maskz_loadu_ps(live, xb[d] + b));
      r2 = _mm512_add_ps(r2, _mm512_mul_ps(dr[d], dr[d]));
    }
    const __mmask16 in = _mm512_mask_cmp_ps_mask(live, r2, lim, _CMP_LT_OQ);
    const __m512i ids = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(b)), iota);
    _mm512_storeu_si512(nl.idx + n, _mm512_maskz_compress_epi32(in, ids));
    for (int d = 0; d < D; ++d) _mm512_storeu_ps(nl.dr[d] + n, _mm512_maskz_compress_ps(in, dr[d]));
    _mm512_storeu_ps(nl.r2 + n, _mm512_maskz_compress_ps(in, r2));
    n += static_cast<std::size_t>(__builtin_popcount(in));
  }
  nl.n = n;
}

/// Left-pack permutations of 8 lanes: nibble k of entry m is the lane of the k-th set bit of m.
inline constexpr std::array<std::uint32_t, 256> kPack8 = [] {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t m = 0; m < 256; ++m) {
    std::uint32_t v = 0, k = 0;
    for (std::uint32_t j = 0; j < 8; ++j)
      if ((m >> j) & 1u) v |= j << (4 * k++);
    t[m] = v;
  }
  return t;
}();

/// collect() for float positions with AVX2: distances 8 candidates at a time, compacted by a permutation
/// from kPack8 (AVX2 has no compress instruction), then plain stores; the same list in the same order as
/// the other two, in collect_avx512's arithmetic. Called only where the CPU has AVX2 (1.5x the portable
/// path's pair rate on an AVX2-only AMD EPYC, BENCHMARKS.md).
template <int D>
__attribute__((target("avx2"))) inline void collect_avx2(const std::array<const float*, D>& xb,
                                                         std::size_t c0, std::size_t m,
                                                         const std::array<float, D>& xa, float rc2,
                                                         NeighbourList<D, float>& nl) {
  const __m256 lim = _mm256_set1_ps(rc2);
  const __m256i iota = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256i shifts = _mm256_setr_epi32(0, 4, 8, 12, 16, 20, 24, 28);
  const __m256i nibble = _mm256_set1_epi32(0xF);
  std::size_t n = nl.n;
  for (std::size_t k = 0; k < m; k += 8) {
    const __m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(m - k)), iota);
    const std::size_t b = c0 + k;
    __m256 dr[D];
    __m256 r2 = _mm256_setzero_ps();
    for (int d = 0; d < D; ++d) {
      dr[d] = _mm256_sub_ps(_mm256_set1_ps(xa[d]), _mm256_maskload_ps(xb[d] + b, live));
      r2 = _mm256_add_ps(r2, _mm256_mul_ps(dr[d], dr[d]));
    }
    const __m256 in = _mm256_and_ps(_mm256_cmp_ps(r2, lim, _CMP_LT_OQ), _mm256_castsi256_ps(live));
    const auto mask = static_cast<std::uint32_t>(_mm256_movemask_ps(in));
    const __m256i perm = _mm256_and_si256(
        _mm256_srlv_epi32(_mm256_set1_epi32(static_cast<int>(kPack8[mask])), shifts), nibble);
    const __m256i ids = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(b)), iota);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(nl.idx + n), _mm256_permutevar8x32_epi32(ids, perm));
    for (int d = 0; d < D; ++d) _mm256_storeu_ps(nl.dr[d] + n, _mm256_permutevar8x32_ps(dr[d], perm));
    _mm256_storeu_ps(nl.r2 + n, _mm256_permutevar8x32_ps(r2, perm));
    n += static_cast<std::size_t>(__builtin_popcount(mask));
  }
  nl.n = n;
}
#endif

#if defined(__x86_64__) && defined(__GNUC__)
/// Adds the shares b[k][j] (rate slot k, lane j < count) to the float rate records of particles idx[j]: the
/// 8 x 8 blocks of shares are transposed in registers (unpack, shuffle, permute) so that each neighbour takes
/// one 8-float load, add and store instead of one per slot. Called only where the CPU has AVX2.
__attribute__((target("avx2"))) inline void scatter_avx2(const float (*b)[kLanes], const std::uint32_t* idx,
                                                         std::size_t count, float* rate) {
  static_assert(kRate == 8 && kLanes % 8 == 0);
  for (std::size_t j0 = 0; j0 < count; j0 += 8) {
    __m256 r[8], t[8], c[8];
    for (int k = 0; k < 8; ++k) r[k] = _mm256_loadu_ps(b[k] + j0);
    for (int k = 0; k < 8; k += 2)
      t[k] = _mm256_unpacklo_ps(r[k], r[k + 1]), t[k + 1] = _mm256_unpackhi_ps(r[k], r[k + 1]);
    for (int k = 0; k < 8; k += 4) {
      r[k] = _mm256_shuffle_ps(t[k], t[k + 2], 0x44), r[k + 1] = _mm256_shuffle_ps(t[k], t[k + 2], 0xEE);
      r[k + 2] = _mm256_shuffle_ps(t[k + 1], t[k + 3], 0x44);
      r[k + 3] = _mm256_shuffle_ps(t[k + 1], t[k + 3], 0xEE);
    }
    for (int k = 0; k < 4; ++k)
      c[k] = _mm256_permute2f128_ps(r[k], r[k + 4], 0x20),
      c[k + 4] = _mm256_permute2f128_ps(r[k], r[k + 4], 0x31);
    const std::size_t m = count - j0 < 8 ? count - j0 : 8;
    for (std::size_t j = 0; j < m; ++j) {
      float* p = rate + std::size_t{idx[j0 + j]} * kRate;
      _mm256_storeu_ps(p, _mm256_add_ps(_mm256_loadu_ps(p), c[j]));
    }
  }
}
#endif

/// Hands the listed neighbours to the interaction "op", kLanes at a time, with r_ab converted to the op's
/// type; each lane accumulates into its own sums in `acc` (a separate object from the read-only op, so loads
/// from the op are hoisted). The list is padded to whole lane blocks with its first neighbour under a zero
/// mask (finite values, no contribution). The order of the sums depends only on the particle order, never
/// on the thread count. With Scatter (the half stencil: each liquid pair visited once, from one side) the op
/// also stores each lane's share of the neighbour b, and op.scatter adds a block's shares to the neighbours
/// after the lane loop, lane by lane (the lanes of a block hold distinct neighbours).
template <int D, bool Moving, bool Scatter = false, class P, class Op, class Acc>
[[gnu::always_inline]] inline void apply(NeighbourList<D, P>& nl, const Op& op, Acc& acc) {
  using T = typename op_real<Op>::type;
  const std::size_t n = nl.n;
  for (std::size_t j = n; j % kLanes != 0; ++j) {  // pad the last lane block
    nl.idx[j] = nl.idx[0], nl.r2[j] = nl.r2[0];
    for_dims<D>([&](auto d) { nl.dr[d][j] = nl.dr[d][0]; });
  }
  const std::uint32_t* __restrict idx = nl.idx;
  const P* __restrict e0 = nl.dr[0];
  const P* __restrict e1 = nl.dr[D == 3 ? 1 : 0];
  const P* __restrict e2 = nl.dr[D - 1];
  const P* __restrict r2 = nl.r2;
  for (std::size_t k = 0; k < n; k += kLanes) {
#ifdef SLOSH_OMP_SIMD
#pragma omp simd
#endif
    for (std::size_t j = 0; j < kLanes; ++j) {
      const bool in = k + j < n;
      const std::size_t i = k + j;
      const T d1 = D == 3 ? T(e1[i]) : T(0);
      if constexpr (Scatter)
        op.template lane<Moving, true>(acc, j, idx[i], in, Rab<D, T>{T(e0[i]), d1, T(e2[i])}, T(r2[i]));
      else
        op.template lane<Moving>(acc, j, idx[i], in, Rab<D, T>{T(e0[i]), d1, T(e2[i])}, T(r2[i]));
    }
    if constexpr (Scatter) op.scatter(acc, idx + k, n - k < kLanes ? n - k : kLanes);
  }
}

/// Visits the neighbours b inside the support from several contiguous index ranges [r[2i], r[2i+1]):
/// collects them into one list (so the lane blocks stay full across short ranges), then applies the op.
/// `how`: the compaction of float positions (collect_avx512 or collect_avx2 where the CPU has them).
template <int D, bool Moving, std::size_t R, bool Scatter = false, class P, class Op, class Acc>
[[gnu::always_inline]] inline void for_ranges(const std::array<const P*, D>& xb,
                                              const std::array<std::size_t, 2 * R>& r, std::size_t nranges,
                                              const std::array<P, D>& xa, P rc2, const Op& op, Acc& acc,
                                              Compaction how = Compaction::Portable) {
  using List = NeighbourList<D, P>;
  List nl;
  for (std::size_t i = 0; i < nranges; ++i) {
    const std::size_t b1 = r[2 * i + 1];
    for (std::size_t c0 = r[2 * i]; c0 < b1; c0 += List::kChunk) {
      if (!nl.room()) apply<D, Moving, Scatter>(nl, op, acc), nl.n = 0;
      const std::size_t m = b1 - c0 < List::kChunk ? b1 - c0 : List::kChunk;
#if defined(__x86_64__) && defined(__GNUC__)
      if constexpr (std::is_same_v<P, float>) {
        if (how == Compaction::Avx512) {
          collect_avx512<D>(xb, c0, m, xa, rc2, nl);
          continue;
        }
        if (how == Compaction::Avx2) {
          collect_avx2<D>(xb, c0, m, xa, rc2, nl);
          continue;
        }
      }
#endif
      collect<D>(xb, c0, m, xa, rc2, nl);
    }
  }
  (void)how;
  if (nl.n > 0) apply<D, Moving, Scatter>(nl, op, acc);
}

/// Visits b in [b0, b1) (one range, double positions).
template <int D, bool Moving, class Op, class Acc>
[[gnu::always_inline]] inline void for_range(const std::array<const double*, D>& xb, std::size_t b0,
                                             std::size_t b1, const Vec<D>& xa, double rc2, const Op& op,
                                             Acc& acc) {
  for_ranges<D, Moving, 1>(xb, std::array<std::size_t, 2>{b0, b1}, 1, xa, rc2, op, acc);
}

/// Read-only view of the particles b in T. Double: the state arrays (stride 1). Float: the pair loop's
/// mirrors, positions relative to the grid's centre and the rest in one record per particle (kRecF or kRecB
/// floats, `stride`). (Loading 16 records whole and transposing them in registers measured no faster on
/// this machine's AMD EPYC than the compiler's per-element loads, so it is not done.)
template <int D, class T = double>
struct Source {
  std::array<const T*, D> x{};
  std::array<const T*, D> v{};
  const T *rho = nullptr, *p_rho2 = nullptr;
  std::size_t stride = 1;      ///< of v, rho and p_rho2
  const float* cs = nullptr;   ///< sound speed (single precision in both: it only scales the viscosity)
  std::size_t cs_stride = 1;   ///< of cs and psi
  const float* psi = nullptr;  ///< boundary: the wall's occupancy (kRecPsi); liquid: none
  const float* rec = nullptr;  ///< float records (float sources)
};

template <int D>
inline Source<D> source(const Fluid<D>& f) {
  Source<D> s;
  for (int d = 0; d < D; ++d) s.x[d] = f.x[d].data(), s.v[d] = f.v[d].data();
  s.rho = f.rho.data(), s.p_rho2 = f.p_rho2.data();
  s.cs = f.rec.data() + kRecCs, s.cs_stride = kRecF;
  return s;
}
template <int D>
inline Source<D> source(const Boundary<D>& bd) {
  Source<D> s;
  for (int d = 0; d < D; ++d) s.x[d] = bd.x[d].data(), s.v[d] = nullptr;
  s.rho = bd.rho.data(), s.p_rho2 = bd.p_rho2.data();
  s.cs = bd.rec.data() + kRecCs, s.cs_stride = kRecB, s.psi = bd.rec.data() + kRecPsi;
  return s;
}
/// The single-precision mirrors (filled by the equation of state before every rate evaluation).
template <int D>
inline Source<D, float> source_f(const Fluid<D>& f) {
  Source<D, float> s;
  const float* r = f.rec.data();
  for (int d = 0; d < D; ++d) s.x[d] = f.xf[d].data(), s.v[d] = r + kRecV + d;
  s.rho = r + kRecRho, s.p_rho2 = r + kRecPRho2, s.stride = kRecF;
  s.cs = r + kRecCs, s.cs_stride = kRecF, s.rec = r;
  return s;
}
template <int D>
inline Source<D, float> source_f(const Boundary<D>& bd) {
  Source<D, float> s;
  const float* r = bd.rec.data();
  for (int d = 0; d < D; ++d) s.x[d] = bd.xf[d].data(), s.v[d] = nullptr;
  s.rho = r + kRecRho, s.p_rho2 = r + kRecPRho2, s.stride = kRecB;
  s.cs = r + kRecCs, s.cs_stride = kRecB, s.rec = r, s.psi = r + kRecPsi;
  return s;
}
template <int D, class T>
inline Source<D, T> source_t(const Fluid<D>& f) {
  if constexpr (std::is_same_v<T, float>)
    return source_f(f);
  else
    return source(f);
}
template <int D, class T>
inline Source<D, T> source_t(const Boundary<D>& bd) {
  if constexpr (std::is_same_v<T, float>)
    return source_f(bd);
  else
    return source(bd);
}

/// Tensile term R of Monaghan (2000) from p_rho2 = P/rho^2 (docs/solver.md: 0.01 P/rho^2 if P > 0, else 0.2
/// |P|/rho^2).
inline double tensile_r(double p_rho2) { return p_rho2 > 0.0 ? 0.01 * p_rho2 : -0.2 * p_rho2; }

/// The run constants the rate op needs, in its arithmetic type.
template <class T>
struct PairConsts {
  T mass, h, eta2, alpha, nu4, tensile, inv_wdp, xsph_pair, pp_min;
  explicit PairConsts(const Params& p)
      : mass(T(p.mass)),
        h(T(p.h)),
        eta2(T(p.eta2)),
        alpha(T(p.alpha)),
        nu4(T(p.nu4)),
        tensile(T(p.tensile)),
        inv_wdp(T(p.inv_wdp)),
        xsph_pair(T(p.xsph_pair)),
        pp_min(T(p.pp_min)) {}
};

/// Rates of particle a (liquid, or boundary with va = 0): continuity, momentum, XSPH, thermal energy and the
/// viscous time-step term, from neighbours b (liquid if Moving, else boundary at rest). T is the pair
/// arithmetic (float by default: r_ab is formed in double, then rounded; checked against double on probes).
/// General = false drops the laminar viscosity and the density diffusion (the paper's settings have
/// neither; the dead terms cost 6-8 % of a step, bench/sph).
template <int D, KernelKind K, class T = double, bool General = true>
struct RateOp {
  using Real = T;
  PairConsts<T> p;
  Kernel<D> ker;
  Source<D, T> src;
  std::array<T, D> va{};
  T rhoa = 0, p_rho2_a = 0, csa = 0, ra = 0;
  T psi_a = 1;    ///< a boundary particle's occupancy (kRecPsi), on its liquid neighbours' pressure term
  T diffuse = 0;  ///< delta h c0 for liquid-liquid pairs, 0 otherwise
  /// Fourtakas et al. (2019): the hydrostatic density difference rho^H_a - rho^H_b = hydro . r_ab, hydro =
  /// rho0 b / c0^2 for the tank frame's body force b = (-a_g, [0,] -g), kg/m^4: their pairwise
  /// rho0 ((1 + rho0 b.r_ab / B)^(1/gamma) - 1) to first order (docs/solver.md section 8); 0 = Molteni &
  /// Colagrossi.
  std::array<T, D> hydro{};
  /// The half stencil's target: the liquid's rate records (Fluid::rate or rate_d, in T) with the raw sums
  /// (acceleration without body forces, XSPH without its factor, density rate), which the neighbours' own
  /// visits add to in a fixed order (step.cpp).
  T* rate = nullptr;
  bool vector_scatter = false;  ///< float records on a CPU with AVX2: scatter_avx2
  struct Acc {
    T acc[D][kLanes] = {}, xs[D][kLanes] = {}, cont[kLanes] = {}, de[kLanes] = {}, mu[kLanes] = {};
    T b[kRate][kLanes] = {};  ///< the last lane block's shares of b by rate slot (Scatter; unused slots 0)
  };

  /// Neighbour b read through the source arrays (any precision).
  template <bool Moving, bool Scatter = false>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t b, bool in, const Rab<D, T> dr,
                                          T r2) const {
    T vb[D];
    const std::size_t k = b * src.stride;
    for_dims<D>([&](auto d) { vb[d] = Moving ? src.v[d][k] : T(0); });
    const T psib = Moving ? T(1) : T(src.psi[b * src.cs_stride]);
    math<Moving, Scatter>(s, j, in, dr, r2, vb, src.rho[k], src.p_rho2[k], T(src.cs[b * src.cs_stride]),
                          psib);
  }

  /// Adds the shares of the first `count` lanes of the last block to their neighbours' rate records
  /// (liquid-liquid pairs: both masses p.mass, so b's terms are a's with r_ab and v_ab reversed).
  [[gnu::always_inline]] inline void scatter(const Acc& s, const std::uint32_t* idx,
                                             std::size_t count) const {
#if defined(__x86_64__) && defined(__GNUC__)
    if constexpr (std::is_same_v<T, float>) {
      if (vector_scatter) return scatter_avx2(s.b, idx, count, rate);
    }
#endif
    for (std::size_t j = 0; j < count; ++j) {
      T* r = rate + std::size_t{idx[j]} * kRate;
      for (std::size_t k = 0; k < 2 * D + 1; ++k) r[k] += s.b[k][j];
    }
  }

  /// The pair terms of a and b; with Scatter (liquid b, same mass) also b's share, and the thermal energy
  /// of both (it is symmetric).
  template <bool Moving, bool Scatter = false>
  [[gnu::always_inline]] inline void math(Acc& s, std::size_t j, bool in, const Rab<D, T> dr, T r2,
                                          const T* vb, const T rb, const T p_rho2_b, const T csb,
                                          const T psib = T(1)) const {
    const T r = std::sqrt(r2);
    const T F = ker.template f_in<K>(r);
    const T W = ker.template w_in<K>(r);
    T dv[D];
    T vr = 0;
    for_dims<D>([&](auto d) {
      dv[d] = va[d] - vb[d];
      vr += dv[d] * dr[d];
    });
    const T inv_rsum = T(1) / (rhoa + rb);  // 1 / (2 rho_bar)
    const T inv_r2e = T(1) / (r2 + p.eta2);
    const T m = in ? p.mass : T(0);
    const T muab = p.h * vr * inv_r2e;
    const T pi_raw = -p.alpha * (csa + csb) * muab * inv_rsum;  // -alpha c_bar mu / rho_bar
    const T pi = vr < T(0) ? pi_raw : T(0);
    const T fw = W * p.inv_wdp, f2 = fw * fw;
    const T tens = p.tensile * f2 * f2 * (ra + (p_rho2_b > T(0) ? T(0.01) * p_rho2_b : T(-0.2) * p_rho2_b));
    // A wall pair carries the liquid's own term by the wall particle's occupancy psi (walls.cpp): b is the
    // wall seen from the liquid (!Moving), a is the wall in its own loop (Moving, full stencil).
    T pp;
    if constexpr (!Moving)
      pp = psib * p_rho2_a + p_rho2_b;
    else if constexpr (!Scatter)
      pp = p_rho2_a + psi_a * p_rho2_b;
    else
      pp = p_rho2_a + p_rho2_b;
    // The floor (wall pairs only) is left out of the liquid pairs' half stencil, the hot loop.
    if constexpr (!(Moving && Scatter)) pp = pp > p.pp_min ? pp : p.pp_min;
    const T mF = m * F;
    const T coef = mF * (pp + pi + tens);
    const T lam = General ? p.nu4 * mF * r2 * inv_rsum * inv_r2e : T(0);
    const T xw = T(2) * m * W * inv_rsum * p.xsph_pair;  // m W / rho_bar
    for_dims<D>([&](auto d) {
      s.acc[d][j] += -coef * dr[d] + lam * dv[d];
      s.xs[d][j] -= xw * dv[d];
    });
    T drho = rhoa - rb;
    if constexpr (General && Moving) for_dims<D>([&](auto d) { drho -= hydro[d] * dr[d]; });
    s.cont[j] += mF * vr + (General && Moving ? diffuse * T(2) * drho * mF / rb : T(0));
    s.de[j] += (Scatter ? T(1) : T(0.5)) * mF * (pp + pi) * vr;
    if constexpr (Scatter) {
      using Slot = RateSlot<D>;
      for_dims<D>([&](auto d) {
        s.b[Slot::kAcc + d][j] = coef * dr[d] - lam * dv[d];
        s.b[Slot::kXs + d][j] = xw * dv[d];
      });
      s.b[Slot::kDrho][j] = mF * vr - (General ? diffuse * T(2) * drho * mF / rhoa : T(0));
    }
    const T amu = in ? std::abs(muab) : T(0);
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
    s.pv[j] += vw * src.p_rho2[b] * rb * rb;
  }
};

/// Sums of the wall pressure of Adami, Hu & Adams (2012, eq. 27) at a boundary particle w from the liquid f
/// around it: w = sum W_wf, pw = sum P_f W_wf, rw = sum rho_f (x_w - x_f) W_wf and vw = sum g_wf v_f W_wf
/// by component, g_wf = max(1 - r_wf^2/dx^2, 0) (the liquid closer than dx, walls.cpp); in the pair loop's
/// type T (the float mirrors with single precision).
template <int D, KernelKind K, class T = double>
struct WallPressureOp {
  using Real = T;
  Kernel<D> ker;
  Source<D, T> src;
  T inv_dx2 = T(0);
  struct Acc {
    T w[kLanes] = {}, pw[kLanes] = {}, rw[D][kLanes] = {}, vw[D][kLanes] = {};
  };
  template <bool Moving>
  [[gnu::always_inline]] inline void lane(Acc& s, std::size_t j, std::size_t b, bool in, const Rab<D, T> dr,
                                          T r2) const {
    const std::size_t k = b * src.stride;
    const T W = in ? ker.template w_in<K>(std::sqrt(r2)) : T(0), rb = src.rho[k];
    const T g = T(1) - r2 * inv_dx2, gw = g > T(0) ? g * W : T(0);
    s.w[j] += W;
    s.pw[j] += W * src.p_rho2[k] * rb * rb;
    for_dims<D>([&](auto d) {
      s.rw[d][j] += W * rb * dr[d];
      s.vw[d][j] += gw * src.v[d][k];
    });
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
template <class T>
inline double lane_sum(const T* v) {
  double s = 0.0;
  for (std::size_t j = 0; j < kLanes; ++j) s += static_cast<double>(v[j]);
  return s;
}

}  // namespace slosh::solver::detail
