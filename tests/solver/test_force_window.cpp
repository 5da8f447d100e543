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
  // Steps do not land on output times: interval i is (t[i-1], t[i]], and each step [t - dt, t] counts in
  // every interval it overlaps, its impulse by the overlap.
  std::size_t straddling = 0;
  for (std::size_t i = 1; i < p.t.size(); ++i) {
    CHECK(p.t[i] == doctest::Approx(0.025 * static_cast<double>(i)).epsilon(1e-12));
    double imp = 0, peak = p.roof[i], shear_imp = 0, shear_peak = std::abs(p.shear[i]);
    for (const auto& st : steps) {
      const double overlap = std::min(st.t, p.t[i]) - std::max(st.t - st.dt, p.t[i - 1]);
      if (overlap <= 0) continue;
      straddling += overlap < st.dt * (1 - 1e-9);
      imp += st.roof * overlap, peak = std::max(peak, st.roof);
      shear_imp += st.shear * overlap, shear_peak = std::max(shear_peak, std::abs(st.shear));
    }
    CAPTURE(i);
    CHECK(p.roof_impulse[i] == doctest::Approx(imp).epsilon(1e-8));  // 9 digits in the CSV
    CHECK(p.roof_peak[i] == doctest::Approx(peak).epsilon(1e-8));
    CHECK(p.shear_impulse[i] == doctest::Approx(shear_imp).epsilon(1e-8));
    CHECK(p.shear_peak[i] == doctest::Approx(shear_peak).epsilon(1e-8));
    CHECK(p.roof_peak[i] >= p.roof[i]);  // the peak includes the sample at t
  }
  CHECK(straddling > 0);  // some steps cross an output time (else the split above is not exercised)
  CHECK(s.roof_force_max_N > 0.0);
  std::filesystem::remove_all(c.out_dir);
}
