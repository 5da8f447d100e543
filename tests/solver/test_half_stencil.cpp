// The rate evaluation's half stencil (each liquid pair visited once, its share of the later particle added to
// that particle's rate record, z-slabs of one parity in parallel; step.cpp) against a brute-force full sum:
// every liquid particle's acceleration, density rate and XSPH correction from all pairs within 2h, each
// summed from its own side over all particles, in double.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "pairs.hpp"
#include "skip.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph.hpp"

using namespace slosh::solver;
using namespace slosh::solver::detail;

namespace {

/// Rates of every liquid particle, kRate per particle in RateSlot order, summed pair by pair over all
/// particles (no cells) in double from the state the evaluation saw.
template <int D, KernelKind K>
std::vector<double> brute_rates(const Sim<D>& s, double ag) {
  const Params& p = s.p;
  const PairConsts<double> pc(p), pw(p.wall_pairs());
  std::array<double, D> hydro{};
  const auto body = p.body_force<D>(ag);
  if (p.fourtakas)
    for (int d = 0; d < D; ++d) hydro[d] = body[d] * p.rho0 / (p.c0 * p.c0);
  std::vector<double> out(s.f.n * kRate, 0.0);
  for (std::size_t a = 0; a < s.f.n; ++a) {
    RateOp<D, K, double, true> op{pc, s.ker, {}};
    for (int d = 0; d < D; ++d) op.va[d] = s.f.v[d][a];
    op.rhoa = s.f.rho[a], op.p_rho2_a = s.f.p_rho2[a], op.csa = s.f.rec[a * kRecF + kRecCs];
    op.ra = tensile_r(s.f.p_rho2[a]), op.diffuse = p.delta_hc0, op.hydro = hydro;
    typename RateOp<D, K, double, true>::Acc acc{};
    auto visit = [&](auto moving, const std::array<std::vector<double>, D>& x, std::size_t b,
                     const double* vb, double rb, double prb, double csb, double psib) {
      double dr[3] = {0, 0, 0}, r2 = 0;
      for (int d = 0; d < D; ++d) dr[d] = s.f.x[d][a] - x[d][b], r2 += dr[d] * dr[d];
      if (r2 >= p.rc2) return;
      op.template math<decltype(moving)::value>(acc, 0, true, Rab<D>{dr[0], dr[1], dr[D - 1]}, r2, vb, rb,
                                                prb, csb, psib);
    };
    for (std::size_t b = 0; b < s.f.n; ++b) {
      if (b == a) continue;
      double vb[D];
      for (int d = 0; d < D; ++d) vb[d] = s.f.v[d][b];
      visit(std::true_type{}, s.f.x, b, vb, s.f.rho[b], s.f.p_rho2[b], s.f.rec[b * kRecF + kRecCs], 1.0);
    }
    op.p = pw;
    const double zero[D] = {};
    for (std::size_t b = 0; b < s.bd.n; ++b)
      visit(std::false_type{}, s.bd.x, b, zero, s.bd.rho[b], s.bd.p_rho2[b], s.bd.rec[b * kRecB + kRecCs],
            s.bd.rec[b * kRecB + kRecPsi]);  // the wall's occupancy (walls.cpp; test_occupancy.cpp)
    double* r = out.data() + a * kRate;
    for (int d = 0; d < D; ++d) {
      r[RateSlot<D>::kAcc + d] = acc.acc[d][0] + body[d];
      r[RateSlot<D>::kXs + d] = p.xsph * acc.xs[d][0];
    }
    r[RateSlot<D>::kDrho] = acc.cont[0];
  }
  return out;
}

/// The rate records of the last evaluation, in double.
template <int D>
std::vector<double> sim_rates(const Sim<D>& s) {
  std::vector<double> r(s.f.n * kRate, 0.0);
  for (std::size_t a = 0; a < s.f.n; ++a)
    for (std::size_t k = 0; k < 2 * D + 1; ++k) r[a * kRate + k] = s.f.rate_at(a, k);
  return r;
}

/// A liquid at rest on its lattice has symmetric neighbourhoods: jitter positions, velocities and densities.
template <int D>
void disturb(Sim<D>& s, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < s.f.n; ++i) {
    for (int d = 0; d < D; ++d) s.f.x[d][i] += 0.25 * s.p.dx * u(rng), s.f.v[d][i] = 0.3 * u(rng);
    s.f.rho[i] *= 1.0 + 0.005 * u(rng);
  }
  s.sort_fluid(false);
}

/// A disturbed state's rates, evaluated with `threads` threads and compaction `how`.
template <int D>
struct Evaluated {
  std::unique_ptr<Sim<D>> sim;
  std::vector<double> rates;  ///< the rate records, in double
};
template <int D>
Evaluated<D> evaluate(const SimulationConfig& c, int threads, Compaction how) {
  Evaluated<D> e{std::make_unique<Sim<D>>(c), {}};
  Sim<D>& s = *e.sim;
  s.p.compaction = how;
  disturb(s, 7);
  slosh::with_threads(threads, [&] {
    s.equation_of_state();
    s.evaluate(0.4 * slosh::kGravity);
  });
  e.rates = sim_rates(s);
  return e;
}

/// Largest error of each rate (acceleration, density rate, XSPH) relative to its root mean square.
template <int D>
std::array<double, 3> relative_errors(const std::vector<double>& got, const std::vector<double>& want) {
  std::array<double, 3> err{}, rms{};
  const std::size_t n = want.size() / kRate;
  auto group = [](std::size_t k) { return k < std::size_t(D) ? 0 : (k == std::size_t(D) ? 1 : 2); };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 2 * D + 1; ++k) rms[group(k)] += want[i * kRate + k] * want[i * kRate + k];
  for (auto& r : rms) r = std::sqrt(r / double(n));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 2 * D + 1; ++k) {
      const auto g = group(k);
      err[g] = std::max(err[g], std::abs(got[i * kRate + k] - want[i * kRate + k]) / rms[g]);
    }
  return err;
}

template <int D>
void check_case(SimulationConfig c, double tol_single) {
  const Compaction best = best_compaction();
  c.precision = "double";
  const auto dbl = evaluate<D>(c, 1, best);
  const Sim<D>& s = *dbl.sim;
  const double ag = 0.4 * slosh::kGravity;
  const auto ref = s.p.kernel == KernelKind::CubicSpline ? brute_rates<D, KernelKind::CubicSpline>(s, ag)
                                                         : brute_rates<D, KernelKind::WendlandC2>(s, ag);
  const std::size_t n = s.f.n;
  c.precision = "single";
  const auto one = evaluate<D>(c, 1, best).rates;
  const auto two = evaluate<D>(c, 2, best).rates;
  const auto portable = evaluate<D>(c, 2, Compaction::Portable).rates;
  const auto ed = relative_errors<D>(dbl.rates, ref), es = relative_errors<D>(one, ref);
  std::printf(
      "half stencil %dD %s, %zu liquid particles: double %.2e %.2e %.2e, single %.2e %.2e %.2e (acc, "
      "drho, xs; max error / rms)\n",
      D, c.formulation.c_str(), n, ed[0], ed[1], ed[2], es[0], es[1], es[2]);
  CHECK(n > 200);
  // Double: rounding only (about 100 terms of up to 30 times the result, 1e-16 each), far below one pair's
  // share (of the order of the result). Single: the float mirrors' rounding of r_ab (2^-24 of |x| <= 0.5 m
  // against dx = 0.04 m, 1e-6) times the same cancellation.
  for (double e : ed) CHECK(e < 1e-9);
  for (double e : es) CHECK(e < tol_single);
  CHECK(one == two);       // independent of the thread count, bit for bit
  CHECK(one == portable);  // the scalar scatter and the AVX2 one add in the same order
}

}  // namespace

TEST_CASE("half stencil: the rates equal a brute-force full sum (3D box, paper formulation)") {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.4,H=0.5");
  c.fill = 0.3;
  c.dx = 0.04;
  check_case<3>(c, 1e-4);
}

TEST_CASE("half stencil: the rates equal a brute-force full sum (2D and 3D, accurate formulation)") {
  for (int dim : {2, 3}) {
    SimulationConfig c;
    c.tank = slosh::Tank::parse(dim == 2 ? "box:L=1,B=1,H=0.8" : "cylinder:R=0.3,H=0.5");
    c.fill = dim == 2 ? 0.5 : 0.3;
    c.dim = dim;
    c.dx = dim == 2 ? 0.02 : 0.04;
    c.formulation = "accurate";
    apply_formulation(c, [](std::string_view) { return false; });
    if (dim == 2)
      check_case<2>(c, 1e-4);
    else
      check_case<3>(c, 1e-4);
  }
}
