// docs/solver.md section 6, test 6: the same probes for 1 and 2 threads, and a checkpoint-resume run equals
// the uninterrupted one (bitwise: the CSV text is compared byte for byte). Tiny cases (unit budget, also
// ASan).
#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

namespace {
SimulationConfig tiny(int dim, const std::string& name) {
  SimulationConfig c;
  c.dim = dim;
  c.tank = slosh::Tank::parse(dim == 2 ? "box:L=0.6,B=0.6,H=0.5" : "cylinder:R=0.25,H=0.4");
  c.fill = dim == 2 ? 0.3 : 0.2;
  c.dx = dim == 2 ? 0.03 : 0.05;
  c.duration = dim == 2 ? 0.08 : 0.03;
  c.output_dt = 0.005;
  c.shepard_every = 5;  // exercise the Shepard phase across the checkpoint
  c.excitation = Excitation::harmonic(1.0, 2.0);
  c.initial_tilt = 0.01;
  c.checkpoint_minutes = 0;
  c.pressure_times = {0.02};
  c.vtk_dt = 0.02;
  c.out_dir = slosh::test::scratch_dir(name);
  return c;
}
}  // namespace

TEST_CASE("determinism: 1 and 2 threads give identical probes (2D box and 3D cylinder)") {
  for (int dim : {2, 3}) {
    auto c1 = tiny(dim, "t1-" + std::to_string(dim));
    auto c2 = tiny(dim, "t2-" + std::to_string(dim));
    c1.threads = 1;
    c2.threads = 2;
    const auto s1 = run_simulation(c1);
    const auto s2 = run_simulation(c2);
    std::printf("determinism %dD: %zu liquid + %zu boundary particles, %llu steps\n", dim, s1.particles.fluid,
                s1.particles.boundary, static_cast<unsigned long long>(s1.steps));
    CHECK(s1.steps == s2.steps);
    const auto p1 = slosh::test::file_bytes(s1.probes_csv), p2 = slosh::test::file_bytes(s2.probes_csv);
    CHECK(p1.size() > 1000);
    CHECK(p1 == p2);
    CHECK(slosh::test::file_bytes(s1.health_csv) == slosh::test::file_bytes(s2.health_csv));
    CHECK(std::filesystem::exists(c1.out_dir / "pressure_t0.020.csv"));
    CHECK(std::filesystem::exists(c1.out_dir / "vtk" / "particles_00001.vtp"));
    std::filesystem::remove_all(c1.out_dir);
    std::filesystem::remove_all(c2.out_dir);
  }
}

namespace {
void check_resume(const std::string& integrator) {
  auto full = tiny(2, "full-" + integrator);
  auto part = tiny(2, "part-" + integrator);
  full.integrator = part.integrator = integrator;
  const auto sf = run_simulation(full);
  // Interrupt part way (the cancel flag is honoured between steps: checkpoint, status Interrupted).
  std::atomic<bool> cancel{false};
  const auto si = run_simulation(
      part,
      [&](const Progress& p) {
        if (p.steps == sf.steps / 2 + 3) cancel = true;
      },
      &cancel);
  CHECK(si.status == RunStatus::Interrupted);
  CHECK(si.steps < sf.steps);
  part.resume = true;
  const auto sr = run_simulation(part);
  CHECK(sr.status == RunStatus::Completed);
  CHECK(sr.resumed);
  CHECK(sr.steps == sf.steps);
  std::printf("resume: interrupted after %llu of %llu steps, resumed to the end\n",
              static_cast<unsigned long long>(si.steps), static_cast<unsigned long long>(sf.steps));
  CHECK(slosh::test::file_bytes(sf.probes_csv) == slosh::test::file_bytes(sr.probes_csv));
  CHECK(slosh::test::file_bytes(sf.health_csv) == slosh::test::file_bytes(sr.health_csv));
  // Resuming with different physics is refused with a clear message.
  auto other = part;
  other.alpha = 0.2;
  CHECK_THROWS_WITH_AS(run_simulation(other), doctest::Contains("different physics"), slosh::InputError);
  std::filesystem::remove_all(full.out_dir);
  std::filesystem::remove_all(part.out_dir);
}
}  // namespace

TEST_CASE("determinism: an interrupted run resumed from its checkpoint equals the uninterrupted run") {
  check_resume("predictor-corrector");
}

TEST_CASE(
    "determinism: the Verlet integrator resumes from its checkpoint (with its state at n - 1) exactly") {
  check_resume("verlet");
}

TEST_CASE("determinism: the Verlet integrator gives identical probes for 1 and 2 threads (2D box)") {
  auto c1 = tiny(2, "verlet-t1"), c2 = tiny(2, "verlet-t2");
  c1.integrator = c2.integrator = "verlet";
  c1.threads = 1, c2.threads = 2;
  const auto s1 = run_simulation(c1), s2 = run_simulation(c2);
  CHECK(s1.steps > 2 * 40);  // past two corrective steps
  CHECK(slosh::test::file_bytes(s1.probes_csv) == slosh::test::file_bytes(s2.probes_csv));
  std::filesystem::remove_all(c1.out_dir);
  std::filesystem::remove_all(c2.out_dir);
}

TEST_CASE(
    "determinism: resumed just before a step that holds an output time, the run equals the uninterrupted "
    "run") {
  // The output row inside that first step is interpolated from a sample taken at the step's start, on the
  // grid as the resumed run finds it (the checkpoint holds particles, not the grid).
  auto full = tiny(2, "full-straddle");
  auto part = tiny(2, "part-straddle");
  const auto sf = run_simulation(full);
  std::atomic<bool> cancel{false};
  double stopped_at = -1.0;
  run_simulation(
      part,
      [&](const Progress& p) {
        if (cancel || p.t < 0.5 * part.duration) return;
        // The next output time lies inside the next step (about as long as this one), not on its ends.
        const double gap = std::ceil(p.t / part.output_dt) * part.output_dt - p.t;
        if (gap > 0.1 * p.step_dt && gap < 0.9 * p.step_dt) cancel = true, stopped_at = p.t;
      },
      &cancel);
  REQUIRE(stopped_at > 0.0);
  part.resume = true;
  const auto sr = run_simulation(part);
  std::printf("resume: interrupted at t = %.6f s, next output inside the next step\n", stopped_at);
  CHECK(slosh::test::file_bytes(sf.probes_csv) == slosh::test::file_bytes(sr.probes_csv));
  std::filesystem::remove_all(full.out_dir);
  std::filesystem::remove_all(part.out_dir);
}

TEST_CASE("robustness: an unstable run stops with a NumericalError naming time and particle") {
  auto c = tiny(2, "unstable");
  c.cfl = 1.0;
  c.first_dt = 0.01;  // far above the CFL limit: the first steps explode
  c.duration = 0.5;
  c.shepard_every = 0;
  c.xsph = 0;
  CHECK_THROWS_WITH_AS(run_simulation(c), doctest::Contains("particle"), slosh::NumericalError);
  CHECK(std::filesystem::exists(c.out_dir / "probes.csv"));
  std::filesystem::remove_all(c.out_dir);
}

TEST_CASE(
    "determinism: output_dt does not change the trajectory, and the shared rows are equal at either rate") {
  // The steps never land on output times (docs/solver.md section 3), so halving output_dt adds rows between
  // the same steps: the shared rows are equal bitwise, and two half windows add up to the whole one.
  auto coarse = tiny(2, "out-coarse");
  auto fine = tiny(2, "out-fine");
  coarse.output_dt = 0.01, fine.output_dt = 0.005;
  coarse.pressure_times.clear(), fine.pressure_times.clear();
  coarse.vtk_dt = fine.vtk_dt = 0;
  const auto sc = run_simulation(coarse), sf = run_simulation(fine);
  CHECK(sc.steps == sf.steps);
  const auto pc = slosh::pipeline::analysis::read_probes(sc.probes_csv);
  const auto pf = slosh::pipeline::analysis::read_probes(sf.probes_csv);
  REQUIRE(pc.t.size() == 9);
  REQUIRE(pf.t.size() == 17);
  for (std::size_t i = 0; i < pc.t.size(); ++i) {
    CAPTURE(i);
    CHECK(pc.t[i] == pf.t[2 * i]);
    CHECK(pc.eta_pos[i] == pf.eta_pos[2 * i]);
    CHECK(pc.eta_wall_neg[i] == pf.eta_wall_neg[2 * i]);
    CHECK(pc.roof[i] == pf.roof[2 * i]);
    CHECK(pc.shear[i] == pf.shear[2 * i]);
    if (i == 0) continue;
    // Sums of the same step terms in another grouping: equal to rounding (9 digits in the CSV).
    const double scale = std::abs(pc.shear_impulse[i]) + 1e-12;
    CHECK(std::abs(pc.shear_impulse[i] - pf.shear_impulse[2 * i - 1] - pf.shear_impulse[2 * i]) <=
          1e-8 * scale);
    // The fine windows hold the same steps and one more sample (at the mid time).
    CHECK(std::max(pf.shear_peak[2 * i - 1], pf.shear_peak[2 * i]) >= pc.shear_peak[i]);
  }
  std::filesystem::remove_all(coarse.out_dir);
  std::filesystem::remove_all(fine.out_dir);
}
