// Unit tests of slosh::pipeline_analysis: CSV columns by name, interpolation, correlation, line fits,
// --only matching. Expected values are worked by hand here, not produced by the code under test.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "slosh/common/error.hpp"
#include "slosh/pipeline/analysis.hpp"
#include "slosh/pipeline/probes.hpp"
#include "temp_files.hpp"

namespace an = slosh::pipeline::analysis;

namespace {
std::string error_of(const std::filesystem::path& p) {
  try {
    an::read_csv(p);
  } catch (const slosh::IoError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("read_csv: columns by name, comments kept, bad rows named by file and line") {
  slosh::test::TempFile f("a.csv", "# a comment\nb,a\n1,2\n3,4\n");
  const auto c = an::read_csv(f.path);
  CHECK(c.comments == std::vector<std::string>{"# a comment"});
  CHECK(c.rows() == 2);
  CHECK(c.col("a") == std::vector<double>{2, 4});
  CHECK(c.col("b") == std::vector<double>{1, 3});
  CHECK(c.has("a"));
  CHECK_FALSE(c.has("c"));
  CHECK_THROWS_WITH_AS(c.col("c"), (f.path.string() + ": no column 'c'").c_str(), slosh::IoError);

  slosh::test::TempFile cells("cells.csv", "a,b\n1,2\n3\n");
  CHECK(error_of(cells.path) == cells.path.string() + ":3: 1 cells, header has 2");
  slosh::test::TempFile word("word.csv", "a,b\n1,x\n");
  CHECK(error_of(word.path) == word.path.string() + ":2: 'x' is not a number");
  slosh::test::TempFile empty("empty.csv", "# only a comment\n");
  CHECK(error_of(empty.path) == empty.path.string() + ": empty CSV");
}

TEST_CASE("read_probes: the solver's columns by name, whatever their order") {
  const std::vector<std::string> names = {"base_shear_impulse_Ns",
                                          "t_s",
                                          "ag_m_s2",
                                          "eta_pos_m",
                                          "eta_neg_m",
                                          "ke_J_per_kg",
                                          "roof_force_N",
                                          "base_shear_N",
                                          "base_moment_Nm",
                                          "mass_kg",
                                          "dt_s",
                                          "eta_pos_outer_m",
                                          "eta_neg_outer_m",
                                          "eta_wall_pos_m",
                                          "eta_wall_neg_m",
                                          "roof_force_peak_N",
                                          "roof_impulse_Ns",
                                          "base_shear_peak_N"};
  std::string text = "# probe lines: x = +1.25 m and x = -1.25 m\n", row;
  for (std::size_t i = 0; i < names.size(); ++i) {
    text += (i ? "," : "") + names[i];
    row += (i ? "," : "") + std::to_string(i);
  }
  slosh::test::TempFile f("probes.csv", text + "\n" + row + "\n");
  const auto p = an::read_probes(f.path);
  CHECK(p.probe_x == 1.25);
  CHECK(p.t == std::vector<double>{1});
  CHECK(p.eta_neg == std::vector<double>{4});
  CHECK(p.shear_impulse == std::vector<double>{0});
  CHECK(p.shear_peak == std::vector<double>{17});
}

TEST_CASE("interp: linear inside, clamped outside, NaN with no samples") {
  const std::vector<double> t = {0, 1, 2}, y = {0, 10, 30};
  CHECK(an::interp(t, y, {-1, 0.5, 1.5, 3}) == std::vector<double>{0, 5, 20, 30});
  CHECK(an::interp(t, y, {1.5, 0.5}) == std::vector<double>{20, 5});  // queries in any order
  const auto none = an::interp({}, {}, {0.0, 1.0});
  REQUIRE(none.size() == 2);
  CHECK(std::isnan(none[0]));
  CHECK(std::isnan(none[1]));
}

TEST_CASE("pearson and fit_line against hand-worked values") {
  // x = 1, 2, 3 and y = 1, 3, 2: deviations (-1, 0, 1) and (-1, 1, 0), r = 1 / (sqrt 2 sqrt 2) = 0.5.
  CHECK(an::pearson({1, 2, 3}, {1, 3, 2}) == doctest::Approx(0.5).epsilon(1e-14));
  CHECK(an::pearson({1, 2, 3, 9}, {1, 3, 2}) == doctest::Approx(0.5).epsilon(1e-14));  // first min(n) samples
  CHECK(std::isnan(an::pearson({1, 1, 1}, {1, 2, 3})));  // constant series: undefined
  CHECK(std::isnan(an::pearson({1}, {1})));
  const auto l = an::fit_line({0, 1, 2, 3}, {1, 3, 5, 7});
  CHECK(l.slope == doctest::Approx(2.0).epsilon(1e-14));
  CHECK(l.intercept == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(std::isnan(an::fit_line({1}, {1}).slope));
  const auto p = an::fit_power_law({1, 2, 4, -1}, {3, 12, 48, 5});  // 3 x^2; x <= 0 left out
  CHECK(p.points == 3);
  CHECK(p.order == doctest::Approx(2.0).epsilon(1e-12));
  CHECK(p.coefficient == doctest::Approx(3.0).epsilon(1e-12));
}

TEST_CASE("max_window_sum: the running sum against every window summed afresh") {
  const std::vector<double> v{0.5, -2, 3, 1, -0.25, 4, -7, 2, 2, 0};
  for (std::size_t k = 1; k <= v.size() + 1; ++k) {
    double brute = 0;  // every window of k samples (shorter at the start), summed from scratch
    for (std::size_t end = 0; end < v.size(); ++end) {
      double s = 0;
      for (std::size_t i = end + 1 > k ? end + 1 - k : 0; i <= end; ++i) s += v[i];
      brute = std::max(brute, s);
    }
    CHECK(an::max_window_sum(v, k) == doctest::Approx(brute).epsilon(1e-14));
  }
  CHECK(an::max_window_sum({-1, -2}, 1) == 0.0);
  // The impact window in output intervals: nearest whole number, at least one.
  CHECK(an::whole_intervals(0.05, 0.01) == 5);
  CHECK(an::whole_intervals(0.05, 0.02) == 3);  // 2.5 rounds away from zero
  CHECK(an::whole_intervals(0.05, 0.2) == 1);
}

TEST_CASE("id_matches: a glob with * or ?, else a substring") {
  CHECK(an::id_matches("sph/*-kobe", "sph/rect-67-kobe"));
  CHECK_FALSE(an::id_matches("sph/*-kobe", "compare/rect-67-kobe"));
  CHECK(an::id_matches("kobe", "compare/rect-67-kobe"));
  CHECK(an::id_matches("sph.box?d.*", "sph.box2d.decay"));
  CHECK_FALSE(an::id_matches("sph.box?d", "sph.box2d.decay"));  // a glob matches the whole id
}
