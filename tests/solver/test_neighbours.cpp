// docs/solver.md section 6, test 2: the cell-list neighbour search equals brute force on random particles.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "pairs.hpp"
#include "skip.hpp"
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

namespace {

/// Records, per visited neighbour, its index, r_ab and r^2 as the pair loop hands them over.
struct RecordOp {
  using Real = float;
  struct Acc {
    std::vector<std::size_t> b;
    std::vector<std::array<float, 4>> geo;  // r_ab by component (x, y, z), r^2
  };
  template <bool Moving>
  void lane(Acc& s, std::size_t, std::size_t b, bool in, const Rab<3, float>& dr, float r2) const {
    if (!in) return;
    s.b.push_back(b);
    s.geo.push_back({dr.d0, dr.d1, dr.d2, r2});
  }
};

// The float pair loop's neighbour list on the given path equals a brute-force search in the same arithmetic.
void check_float_lists(Compaction how) {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.4,H=0.5");
  c.fill = 0.3;
  c.dx = 0.04;
  Sim<3> s(c);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3 * c.dx, 0.3 * c.dx);
  for (std::size_t i = 0; i < s.f.n; ++i)
    for (int d = 0; d < 3; ++d) s.f.x[d][i] += jitter(rng);
  s.sort_fluid(false);
  s.equation_of_state();  // fills the float position mirrors
  const Source<3, float> fs = source_f(s.f);
  const float rc2 = static_cast<float>(s.p.rc2);
  const char* name = to_string(how);
  if (how > best_compaction())
    slosh::test::skip_case(std::string("this CPU has no ") + name + ": its compaction path cannot run");
  std::size_t total = 0, mismatches = 0, geometry = 0;
  for (std::size_t a = 0; a < s.f.n; ++a) {
    std::array<float, 3> xa{};
    for (int d = 0; d < 3; ++d) xa[d] = s.f.xf[d][a];
    std::array<int, 3> cell{};
    for (int d = 0; d < 3; ++d) cell[d] = s.grid.coord(s.f.x[d][a], d);
    std::array<std::size_t, 2 * Grid<3>::kRows> rows{}, rg{};
    s.grid.rows(cell, rows);
    s.grid.ranges(rows, s.grid.fstart, rg);
    RecordOp::Acc acc;
    for_ranges<3, true, Grid<3>::kRows>(fs.x, rg, Grid<3>::kRows, xa, rc2, RecordOp{}, acc, how);
    // Brute force in the same float arithmetic: r_ab = x_a - x_b by component, r^2 summed x, y, z.
    std::vector<std::size_t> want;
    for (std::size_t b = 0; b < s.f.n; ++b) {
      float r2 = 0.0f;
      for (int d = 0; d < 3; ++d) r2 += (xa[d] - s.f.xf[d][b]) * (xa[d] - s.f.xf[d][b]);
      if (r2 < rc2) want.push_back(b);
    }
    std::vector<std::size_t> got = acc.b;
    std::sort(got.begin(), got.end());
    total += want.size();
    if (got != want) ++mismatches;
    for (std::size_t k = 0; k < acc.b.size(); ++k) {
      const std::size_t b = acc.b[k];
      const auto& e = acc.geo[k];
      bool ok = true;
      for (int d = 0; d < 3; ++d) ok = ok && e[d] == xa[d] - s.f.xf[d][b];
      ok = ok && std::abs(e[3] - (e[0] * e[0] + e[1] * e[1] + e[2] * e[2])) <= 1e-6f * e[3];
      if (!ok) ++geometry;
    }
  }
  std::printf("float neighbours (%s): %zu particles, %zu pairs, %zu lists differ, %zu wrong r_ab\n", name,
              s.f.n, total, mismatches, geometry);
  CHECK(total > 50 * s.f.n);  // a full 3D neighbourhood: not vacuous
  CHECK(mismatches == 0);
  CHECK(geometry == 0);
}

}  // namespace

TEST_CASE("neighbours: the float pair loop's list (portable compaction) equals brute force") {
  check_float_lists(Compaction::Portable);
}

TEST_CASE("neighbours: the float pair loop's list (AVX2 compaction) equals brute force") {
  check_float_lists(Compaction::Avx2);
}

TEST_CASE("neighbours: the float pair loop's list (AVX-512 compaction) equals brute force") {
  check_float_lists(Compaction::Avx512);
}
