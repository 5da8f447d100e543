// The roof and base-shear force windows of docs/solver.md section 3 on a real 95 % run: probes.csv's
// per-interval peak and impulse against the force of every time step, read by the test from the progress
// callback. Validation budget: the study's box at dx 0.2 m for 0.3 s, about 30 s on one core.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

TEST_CASE("force window: on a 95 % run, probes.csv's peak and impulse are those of every step") {
  // The study's box at 95 % fill, dx 0.2 m: 2h = 0.64 m > the 0.15 m freeboard, so the roof is loaded from
  // t = 0; 0.3 s of a 0.3 g harmonic at 0.5 Hz.
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=3,B=3,H=3");
  c.fill = 2.85;
  c.dx = 0.2;
  c.duration = 0.3;
  c.output_dt = 0.025;
  c.excitation = Excitation::harmonic(0.3 * slosh::kGravity, 0.5);
  c.threads = 1;
  c.checkpoint_minutes = 0;
  c.out_dir = slosh::test::scratch_dir("force-window");
  struct Step {
    double t, dt, roof, shear;
  };
  std::vector<Step> steps;
  const auto s = run_simulation(c, [&](const Progress& p) {
    steps.push_back({p.t, p.step_dt, p.roof_force_N, p.base_shear_N});
  });
  const auto p = slosh::pipeline::analysis::read_probes(s.probes_csv);
  REQUIRE(p.t.size() == 13);
  std::size_t k = 0;
  for (std::size_t i = 1; i < p.t.size(); ++i) {
    double imp = 0, peak = p.roof[i], shear_imp = 0, shear_peak = std::abs(p.shear[i]);
    for (; k < steps.size() && steps[k].t <= p.t[i] + 1e-9; ++k) {
      imp += steps[k].roof * steps[k].dt, peak = std::max(peak, steps[k].roof);
      shear_imp += steps[k].shear * steps[k].dt, shear_peak = std::max(shear_peak, std::abs(steps[k].shear));
    }
    CAPTURE(i);
    CHECK(p.roof_impulse[i] == doctest::Approx(imp).epsilon(1e-8));  // 9 digits in the CSV
    CHECK(p.roof_peak[i] == doctest::Approx(peak).epsilon(1e-8));
    CHECK(p.shear_impulse[i] == doctest::Approx(shear_imp).epsilon(1e-8));
    CHECK(p.shear_peak[i] == doctest::Approx(shear_peak).epsilon(1e-8));
    CHECK(p.roof_peak[i] >= p.roof[i]);  // the peak includes the sample at t
  }
  CHECK(k == steps.size());
  CHECK(s.roof_force_max_N > 0.0);
  std::filesystem::remove_all(c.out_dir);
}
