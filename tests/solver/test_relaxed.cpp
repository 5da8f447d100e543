// The relaxed initial packing (docs/solver.md section 8): a still tank started from it stays still; the
// run is the same on 1 and 2 threads and when resumed. Validation label: each relaxation takes ~2 s (minutes
// under the sanitizers).
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include <nlohmann/json.hpp>

#include "probe_io.hpp"
#include "slosh/common/io.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph.hpp"

using namespace slosh::solver;

namespace {

SimulationConfig rest_tank(const std::string& packing) {
  SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=1,B=0.8,H=0.8");
  c.fill = 0.4;
  c.dx = 0.1;
  c.formulation = "accurate";
  apply_formulation(c, [](std::string_view) { return false; });
  c.packing = packing;  // at the set's h = 1.59 dx (with its wall occupancy: without, it does not converge)
  c.validate();
  return c;
}

/// Largest liquid speed over `steps` time steps from the state at t = 0, m/s.
double max_speed(detail::Sim<3>& s, int steps) {
  double vmax = 0.0;
  for (int k = 0; k < steps; ++k) {
    s.advance(s.dt, 0.0, 0.0);
    s.dt = s.cfl_dt();
    for (std::size_t i = 0; i < s.f.n; ++i)
      vmax = std::max(
          vmax, std::sqrt(s.f.v[0][i] * s.f.v[0][i] + s.f.v[1][i] * s.f.v[1][i] + s.f.v[2][i] * s.f.v[2][i]));
  }
  return vmax;
}

}  // namespace

TEST_CASE("relaxed packing: the forces balance at t = 0 and a still tank stays still") {
  const SimulationConfig c = rest_tank("relaxed");
  detail::Sim<3> lattice(rest_tank("lattice")), relaxed(c);
  relaxed.relax();
  CAPTURE(relaxed.relaxation.iterations);
  CAPTURE(relaxed.relaxation.residual);
  REQUIRE(relaxed.relaxation.applied);
  CHECK(relaxed.relaxation.converged);
  CHECK(relaxed.relaxation.iterations < detail::kRelaxMaxIterations);
  // The state at t = 0: at rest, hydrostatic densities of the new heights, no particle outside the tank.
  for (std::size_t i = 0; i < relaxed.f.n; ++i) {
    CHECK(relaxed.f.v[2][i] == 0.0);
    CHECK(relaxed.f.rho[i] == relaxed.hydrostatic_rho(c.fill - relaxed.f.x[2][i]));
    CHECK(relaxed.f.x[2][i] > 0.0);
    CHECK(std::abs(relaxed.f.x[0][i]) < relaxed.model.half_x);
  }
  relaxed.equation_of_state();
  CHECK(relaxed.evaluate(0.0).max_acc <= detail::kRelaxTolerance * c.gravity);
  // docs/solver.md section 8: a still tank moves at less than 1e-3 sqrt(gD). From the lattice the free
  // surface's imbalance sets it moving at several times that within the first second.
  const double bound = 1e-3 * std::sqrt(c.gravity * c.fill);
  const double v_relaxed = max_speed(relaxed, 1000), v_lattice = max_speed(lattice, 1000);
  CAPTURE(v_relaxed);
  CAPTURE(v_lattice);
  CHECK(relaxed.t > 0.5);
  CHECK(v_relaxed < bound);
  CHECK(v_lattice > 3.0 * bound);
}

TEST_CASE("relaxed packing: stopped at its cap, it returns the state of the lowest residual it passed") {
  // Brute force over the caps: relax(k) walks the same deterministic path as relax(k + 10) for its first k
  // iterations, so its residual is the least over a growing prefix (never above the last cap's), and the
  // state returned must re-evaluate to it. A relaxation that returned its last iterate fails the first
  // check: the largest acceleration rises on the way (FIRE's uphill restarts).
  const SimulationConfig c = rest_tank("relaxed");
  double last = std::numeric_limits<double>::infinity();
  int kept = 0;
  for (int cap = 0; cap <= 300; cap += 10) {
    detail::Sim<3> s(c);
    s.relax(cap);
    CAPTURE(cap);
    const double r = s.relaxation.residual;
    CHECK(s.relaxation.iterations == cap);
    CHECK_FALSE(s.relaxation.converged);
    CHECK(r <= last);
    kept += r == last;
    last = r;
    s.equation_of_state();  // relax() left the hydrostatic densities of the returned heights
    CHECK(s.evaluate(0.0).max_acc == doctest::Approx(r).epsilon(1e-5));  // float pair sums, re-sorted
  }
  CHECK(kept > 0);  // some caps ended past the lowest state: the test saw a return of an earlier state
}

TEST_CASE("relaxed packing: a relaxed run is the same on 1 and 2 threads, and resumed from its checkpoint") {
  auto cfg = [](const std::string& name, int threads) {
    SimulationConfig c = rest_tank("relaxed");
    c.duration = 0.06, c.output_dt = 0.005, c.checkpoint_minutes = 0, c.threads = threads;
    c.out_dir = slosh::test::scratch_dir(name);
    return c;
  };
  const auto s1 = run_simulation(cfg("relax-t1", 1)), s2 = run_simulation(cfg("relax-t2", 2));
  CHECK(slosh::test::file_bytes(s1.probes_csv) == slosh::test::file_bytes(s2.probes_csv));
  CHECK(slosh::test::file_bytes(s1.health_csv) == slosh::test::file_bytes(s2.health_csv));
  auto part = cfg("relax-part", 2);
  std::atomic<bool> cancel{false};
  const auto si = run_simulation(
      part, [&](const Progress& p) { cancel = p.steps == s1.steps / 2; }, &cancel);
  REQUIRE(si.status == RunStatus::Interrupted);
  part.resume = true;
  const auto sr = run_simulation(part);
  CHECK(sr.steps == s1.steps);
  CHECK(slosh::test::file_bytes(s1.probes_csv) == slosh::test::file_bytes(sr.probes_csv));
  auto packing = [](const RunSummary& s) {
    return nlohmann::json::parse(std::ifstream(s.run_json)).at("packing");
  };
  CHECK(packing(s1).at("relaxed") == true);
  CHECK(packing(s1).at("converged") == true);
  CHECK(packing(sr) == packing(s1));  // the record survives the checkpoint
  for (const auto* s : {&s1, &s2, &sr}) std::filesystem::remove_all(s->run_json.parent_path());
}

TEST_CASE("relaxed packing: a run started from a shared packing state is the run that relaxed itself") {
  auto cfg = [](const std::string& name) {
    SimulationConfig c = rest_tank("relaxed");
    c.duration = 0.06, c.output_dt = 0.005, c.checkpoint_minutes = 0, c.threads = 2;
    c.excitation = Excitation::harmonic(0.2, 0.8);
    c.out_dir = slosh::test::scratch_dir(name);
    return c;
  };
  const auto record = [](const RunSummary& s) {
    return nlohmann::json::parse(std::ifstream(s.run_json)).at("packing");
  };
  const auto state = slosh::test::scratch_dir("packing-state") / "state.bin";
  std::filesystem::create_directories(state.parent_path());
  const auto own = run_simulation(cfg("pk-own"));
  auto shared = cfg("pk-write");
  shared.packing_state = state;
  const auto written = run_simulation(shared);  // no state yet: relaxes and writes it
  shared.out_dir = slosh::test::scratch_dir("pk-read");
  const auto read = run_simulation(shared);
  CHECK(record(written).at("read_from_state_file") == false);
  CHECK(record(read).at("read_from_state_file") == true);
  for (const auto* s : {&written, &read}) {
    CHECK(slosh::test::file_bytes(own.probes_csv) == slosh::test::file_bytes(s->probes_csv));
    CHECK(slosh::test::file_bytes(own.health_csv) == slosh::test::file_bytes(s->health_csv));
    CHECK(record(*s).at("iterations") == record(own).at("iterations"));
    CHECK(record(*s).at("residual_m_s2") == record(own).at("residual_m_s2"));
  }

  SUBCASE("the key: the motion, window, probe lines and outputs do not enter it; the physics does") {
    SimulationConfig other = shared;
    other.excitation = Excitation::none(), other.start = 3.0, other.duration = 9.0, other.output_dt = 0.1;
    other.probe_inset = 0.05, other.pressure_times = {0.5}, other.threads = 1;
    CHECK(packing_key(other) == packing_key(shared));
    for (auto change : {+[](SimulationConfig& c) { c.fill = 0.5; }, +[](SimulationConfig& c) { c.dx = 0.09; },
                        +[](SimulationConfig& c) { c.alpha = 0.02; },
                        +[](SimulationConfig& c) { c.wall_occupancy = "full"; }}) {
      SimulationConfig changed = shared;
      change(changed);
      CHECK(packing_key(changed) != packing_key(shared));
    }
  }
  SUBCASE("a state of another tank and fill is relaxed anew and replaced") {
    SimulationConfig deeper = shared;
    deeper.fill = 0.5, deeper.validate();
    const PackingSummary first = prepare_packing(deeper), again = prepare_packing(deeper);
    CHECK_FALSE(first.read);
    CHECK(again.read);
    CHECK(again.iterations == first.iterations);
    CHECK(prepare_packing(shared).read == false);  // the file held the deeper tank's state
  }
  SUBCASE("a damaged state is an error naming the file; a lattice run cannot name one") {
    const std::string bytes = slosh::test::file_bytes(state);
    slosh::write_text_atomic(state, bytes.substr(0, bytes.size() / 2));
    const std::string truncated = state.string() + ": packing state is truncated or damaged";
    CHECK_THROWS_WITH_AS(run_simulation(shared), truncated.c_str(), slosh::InputError);
    slosh::write_text_atomic(state, bytes + "x");
    CHECK_THROWS_WITH_AS(run_simulation(shared), doctest::Contains("trailing bytes"), slosh::InputError);
    std::string twice = bytes;  // the last id made equal to the one before it
    std::copy_n(bytes.end() - 8, 4, twice.end() - 4);
    slosh::write_text_atomic(state, twice);
    CHECK_THROWS_WITH_AS(run_simulation(shared), doctest::Contains("particle ids are damaged"),
                         slosh::InputError);
    slosh::write_text_atomic(state, "not a state");
    CHECK_THROWS_WITH_AS(run_simulation(shared), doctest::Contains("not a slosh packing state"),
                         slosh::InputError);
    SimulationConfig lattice = rest_tank("lattice");
    lattice.packing_state = state;
    CHECK_THROWS_WITH_AS(lattice.validate(), doctest::Contains("packing_state: needs packing 'relaxed'"),
                         slosh::InputError);
  }
  for (const auto* s : {&own, &written, &read}) std::filesystem::remove_all(s->run_json.parent_path());
  std::filesystem::remove_all(state.parent_path());
}

TEST_CASE("relaxed packing: an interruption while it relaxes stops the relaxation and writes nothing") {
  SimulationConfig c = rest_tank("relaxed");
  c.duration = 0.05, c.checkpoint_minutes = 0, c.threads = 2, c.vtk_dt = 0.01;
  c.out_dir = slosh::test::scratch_dir("pk-cancel");
  std::filesystem::create_directories(c.out_dir);
  const auto state = c.out_dir / "state.bin";
  const auto earlier = c.out_dir / "probes.csv";  // an earlier run's file in the folder
  slosh::write_text_atomic(earlier, "an earlier run\n");
  c.packing_state = state;
  std::atomic<bool> stop{true};
  const RunSummary s = run_simulation(c, {}, &stop);
  CHECK(s.status == RunStatus::Interrupted);
  CHECK(s.while_relaxing);
  CHECK(s.steps == 0);
  CHECK(slosh::test::file_bytes(earlier) == "an earlier run\n");
  for (const char* name : {"checkpoint.bin", "run.json", "health.csv", "state.bin", "vtk"})
    CHECK_MESSAGE(!std::filesystem::exists(c.out_dir / name), name);
  const PackingSummary none = prepare_packing(c, &stop);
  CHECK(none.interrupted);
  CHECK(none.iterations == 0);
  CHECK_FALSE(std::filesystem::exists(state));

  // Set while it iterates (this relaxation takes about 2 500 iterations, 1-2 s; 0.2 s in, a few hundred are
  // done): it stops there.
  stop = false;
  std::thread setter([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
  });
  const PackingSummary part = prepare_packing(c, &stop);
  setter.join();
  CAPTURE(part.iterations);
  CHECK(part.interrupted);
  CHECK(part.iterations > 0);
  CHECK_FALSE(std::filesystem::exists(state));
  stop = false;
  const PackingSummary full = prepare_packing(c, &stop);
  CHECK_FALSE(full.interrupted);
  CHECK(full.converged);
  CHECK(full.iterations > part.iterations);
  CHECK(std::filesystem::exists(state));
  std::filesystem::remove_all(c.out_dir);
}
