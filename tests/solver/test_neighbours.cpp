// solver.md section 6, test 2: the cell-list neighbour search equals brute force on random particles.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "pairs.hpp"
#include "sph.hpp"

using namespace slosh::solver;
using namespace slosh::solver::detail;

namespace {

/// Collects the neighbours the pair loop visits (in the support).
struct CollectOp {
  struct Acc {
    std::vector<std::size_t> got;
  };
  template <bool Moving, class V>
  void lane(Acc& s, std::size_t, std::size_t b, bool in, const V&, double) const {
    if (in) s.got.push_back(b);
  }
};

template <int D>
void check_random(const SimulationConfig& cfg, unsigned seed) {
  Sim<D> s(cfg);
  // Scatter the liquid particles uniformly at random inside the tank (overlaps are fine for this test).
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-s.model.half_x, s.model.half_x),
      uy(-s.model.half_y, s.model.half_y), uz(0.0, s.model.height);
  for (std::size_t i = 0; i < s.f.n; ++i) {
    s.f.x[0][i] = ux(rng);
    if constexpr (D == 3) s.f.x[1][i] = uy(rng);
    s.f.x[D - 1][i] = uz(rng);
  }
  s.sort_fluid(false);
  std::size_t total = 0, mismatches = 0;
  const Source<D> fs = source(s.f);
  for (std::size_t a = 0; a < s.f.n; ++a) {
    Vec<D> xa;
    for (int d = 0; d < D; ++d) xa[d] = s.f.x[d][a];
    std::vector<std::size_t> want;
    const CollectOp op;
    CollectOp::Acc acc;
    s.for_each_fluid_neighbour_row(
        xa, [&](std::size_t b0, std::size_t b1) { for_range<D, true>(fs.x, b0, b1, xa, s.p.rc2, op, acc); });
    auto& got = acc.got;
    for (std::size_t b = 0; b < s.f.n; ++b) {
      double r2 = 0;
      for (int d = 0; d < D; ++d) r2 += (xa[d] - s.f.x[d][b]) * (xa[d] - s.f.x[d][b]);
      if (r2 < s.p.rc2) want.push_back(b);
    }
    std::sort(got.begin(), got.end());
    total += want.size();
    if (got != want) ++mismatches;
  }
  std::printf("neighbours %dD: %zu particles, %zu pairs within 2h, %zu particles with a different list\n", D,
              s.f.n, total, mismatches);
  CHECK(total > s.f.n);  // the test is not vacuous
  CHECK(mismatches == 0);
}

}  // namespace

TEST_CASE("neighbours: cell list equals brute force, random particles, 2D and 3D") {
  SimulationConfig c2;
  c2.tank = slosh::Tank::parse("box:L=1,B=1,H=0.8");
  c2.fill = 0.4;
  c2.dim = 2;
  c2.dx = 0.04;
  check_random<2>(c2, 1);
  SimulationConfig c3;
  c3.tank = slosh::Tank::parse("cylinder:R=0.3,H=0.5");
  c3.fill = 0.3;
  c3.dx = 0.05;
  check_random<3>(c3, 2);
}
