// solver.md section 6, test 2: the cell-list neighbour search equals brute force on random particles.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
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

}  // namespace

TEST_CASE(
    "neighbours: the float pair loop's list (rows in reach, portable and AVX-512 compaction) equals brute "
    "force "
    "after a move within the skin") {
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
  // Then move every particle by up to 0.02 h (less than the skin/2 = 0.025 h a sort allows): the pair loop
  // reads the cells as sorted, and the rows it skips (Grid::rows_in_reach) must allow for the move (disp).
  std::uniform_real_distribution<double> move(-0.02 * s.p.h / std::sqrt(3.0), 0.02 * s.p.h / std::sqrt(3.0));
  for (std::size_t i = 0; i < s.f.n; ++i)
    for (int d = 0; d < 3; ++d) s.f.x[d][i] += move(rng);
  s.g.disp = 0.02 * s.p.h;
  s.equation_of_state();  // fills the float position mirrors
  const Source<3, float> fs = source_f(s.f);
  const float rc2 = static_cast<float>(s.p.rc2);
  std::vector<bool> paths{false};
  if (s.p.avx512) paths.push_back(true);  // the AVX-512 compaction only where the CPU has it
  for (bool avx512 : paths) {
    std::size_t total = 0, mismatches = 0, geometry = 0, skipped = 0;
    for (std::size_t a = 0; a < s.f.n; ++a) {
      std::array<float, 3> xa{};
      for (int d = 0; d < 3; ++d) xa[d] = s.f.xf[d][a];
      // The cell a was sorted into (as the rate loop sees it), and the rows in reach of its position now.
      const auto ci = static_cast<std::size_t>(
          std::upper_bound(s.g.fstart.begin(), s.g.fstart.end(), static_cast<std::uint32_t>(a)) -
          s.g.fstart.begin() - 1);
      const auto cell = s.g.unlinear(ci);
      std::array<std::size_t, 2 * Grid<3>::kRows> rows{}, rg{};
      s.g.rows(cell, rows);
      const Vec<3> xd{s.f.x[0][a], s.f.x[1][a], s.f.x[2][a]};
      const std::uint32_t mask = s.g.rows_in_reach(cell, xd, std::sqrt(s.p.rc2) * (1.0 + 1e-4));
      const std::size_t nr = s.g.ranges(rows, mask, s.g.fstart, rg);
      skipped += Grid<3>::kRows - nr;
      RecordOp::Acc acc;
      for_ranges<3, true, Grid<3>::kRows>(fs.x, rg, nr, xa, rc2, RecordOp{}, acc, avx512);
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
    std::printf(
        "float neighbours (%s): %zu particles, %zu pairs, %zu lists differ, %zu wrong r_ab, %zu of %zu rows "
        "skipped\n",
        avx512 ? "AVX-512" : "portable", s.f.n, total, mismatches, geometry, skipped, s.f.n * Grid<3>::kRows);
    CHECK(total > 50 * s.f.n);  // a full 3D neighbourhood: not vacuous
    CHECK(skipped > s.f.n);     // rows were skipped: the skipping is tested
    CHECK(mismatches == 0);
    CHECK(geometry == 0);
  }
}

TEST_CASE("neighbours: a row just beyond 2h is skipped, and kept once the particles may have moved (disp)") {
  // Cells of (2h + skin) / 2 with h = 0.1 m; a particle of cell (5, 5, 5) placed 2h (1 + 0.005) from the
  // nearest corner of its (dy, dz) = (+2, +2) row, in the y-z plane.
  const double h = 0.1, skin = 0.005, side = (2 * h + skin) / 2;
  Grid<3> g;
  g.setup({0, 0, 0}, {1, 1, 1}, side, skin);
  const std::array<int, 3> c{5, 5, 5};
  const double corner = 7 * side, off = 2 * h * 1.005 / std::sqrt(2.0);
  const Vec<3> x{g.lo[0] + 5.5 * side, g.lo[1] + corner - off, g.lo[2] + corner - off};
  REQUIRE(g.coord(x[1], 1) == 5);
  REQUIRE(g.coord(x[2], 2) == 5);
  const double reach = 2 * h * (1 + 1e-4);
  const int corner_row = (2 + 2) * 5 + (2 + 2), beside = (2 + 2) * 5 + (1 + 2);  // rows() order: dz, then dy
  g.disp = 0.0;
  const std::uint32_t still = g.rows_in_reach(c, x, reach);
  CHECK((still >> corner_row & 1u) == 0u);
  CHECK((still >> beside & 1u) == 1u);
  g.disp = 0.001;  // a neighbour may have moved 1 mm towards x since the sort: the corner row is in reach
  const std::uint32_t moved = g.rows_in_reach(c, x, reach);
  CHECK((moved >> corner_row & 1u) == 1u);
  CHECK((moved & still) == still);  // growing disp only adds rows
}
