// Formulation options that the verification cases do not exercise: the viscosity factor of liquid-wall
// pairs (DualSPHysics' ViscoBoundFactor). Tiny 2D runs (unit budget, also ASan).
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>

#include "probe_io.hpp"
#include "slosh/solver/simulation.hpp"

using namespace slosh::solver;

namespace {

SimulationConfig released(const std::string& name, double wall_factor) {
  SimulationConfig c;
  c.dim = 2;
  c.tank = slosh::Tank::parse("box:L=0.6,B=0.6,H=0.5");
  c.fill = 0.3;
  c.dx = 0.04;
  c.duration = 0.3;
  c.output_dt = 0.02;
  c.initial_tilt = 0.04;
  c.excitation = Excitation::none();
  c.viscosity_wall_factor = wall_factor;
  c.threads = 1;
  c.checkpoint_minutes = 0;
  c.out_dir = slosh::test::scratch_dir(name);
  return c;
}

/// Kinetic energy per kg over the run's second half (the probes' ke_J_per_kg column).
double late_ke(const RunSummary& s) {
  const auto ke = slosh::pipeline::analysis::read_probes(s.probes_csv).ke;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = ke.size() / 2; i < ke.size(); ++i) sum += ke[i], ++n;
  return sum / static_cast<double>(n);
}

}  // namespace

TEST_CASE("options: viscosity_wall_factor is validated by name") {
  auto c = released("validate", -0.5);
  CHECK_THROWS_WITH_AS(c.validate(), doctest::Contains("viscosity_wall_factor"), slosh::InputError);
}

TEST_CASE("options: the wall viscosity factor scales only the viscosity of liquid-wall pairs") {
  // With the paper's alpha = 0.1 the wall pairs take energy out of the released tilt: without them
  // (factor 0) more kinetic energy remains.
  auto c1 = released("wall1", 1.0), c0 = released("wall0", 0.0);
  const auto s1 = run_simulation(c1), s0 = run_simulation(c0);
  const double ke1 = late_ke(s1), ke0 = late_ke(s0);
  std::printf("wall viscosity: mean KE over 0.15-0.3 s %.4e J/kg (factor 1) vs %.4e J/kg (factor 0)\n", ke1,
              ke0);
  CHECK(ke0 > ke1);
  // Without any viscosity (alpha = 0) the factor has nothing to scale: identical probes.
  auto a1 = released("alpha0-1", 1.0), a0 = released("alpha0-0", 0.0);
  a1.alpha = a0.alpha = 0.0;
  a1.duration = a0.duration = 0.1;
  const auto r1 = run_simulation(a1), r0 = run_simulation(a0);
  CHECK(slosh::test::file_bytes(r1.probes_csv) == slosh::test::file_bytes(r0.probes_csv));
  for (const auto& c : {c1, c0, a1, a0}) std::filesystem::remove_all(c.out_dir);
}
