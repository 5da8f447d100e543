// The single-precision pair arithmetic (the default) checked against double precision on the probes.
// A 2D box under harmonic base motion for 1 s; the wall elevations and the base shear and moment of the two
// runs must agree to 1e-4 of their peaks. Where the tolerance comes from: it is 100 times tighter than the
// tightest accuracy the solver's verification asks of these probes (the 1-2 % of docs/solver.md section 6),
// so the float path cannot move any verified number; the observed difference is about 1e-7 (float rounding).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

TEST_CASE("precision: single-precision pair arithmetic equals double on the probes (2D harmonic, 1 s)") {
  auto run = [](const std::string& precision) {
    SimulationConfig c;
    c.dim = 2;
    c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.6");
    c.fill = 0.3;
    c.dx = 0.015;
    c.duration = 1.0;
    c.output_dt = 0.01;
    c.excitation = Excitation::harmonic(0.05 * 9.81, 1.0);
    c.checkpoint_minutes = 0;
    c.pressure_series_dt = 0;
    c.precision = precision;
    c.out_dir = slosh::test::scratch_dir("precision-" + precision);
    const auto s = run_simulation(c);
    auto probes = slosh::pipeline::analysis::read_probes(s.probes_csv);
    std::filesystem::remove_all(c.out_dir);
    return probes;
  };
  const auto single = run("single"), dbl = run("double");
  REQUIRE(single.t.size() == dbl.t.size());
  REQUIRE(single.t.size() > 90);
  using Column = std::vector<double> slosh::pipeline::analysis::Probes::*;
  const std::pair<const char*, Column> columns[] = {
      {"eta_pos_m", &slosh::pipeline::analysis::Probes::eta_pos},
      {"eta_neg_m", &slosh::pipeline::analysis::Probes::eta_neg},
      {"base_shear_N", &slosh::pipeline::analysis::Probes::shear},
      {"base_moment_Nm", &slosh::pipeline::analysis::Probes::moment}};
  for (const auto& [name, col] : columns) {
    const auto &a = single.*col, &b = dbl.*col;
    double peak = 0, diff = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      peak = std::max(peak, std::abs(b[i]));
      diff = std::max(diff, std::abs(a[i] - b[i]));
    }
    std::printf("precision: %s peak %.5g, max |single - double| %.3g (%.2g of the peak, tolerance 1e-4)\n",
                name, peak, diff, diff / peak);
    CHECK(peak > 0);
    CHECK(diff <= 1e-4 * peak);
  }
}
