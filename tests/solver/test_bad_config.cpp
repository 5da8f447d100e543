// The solver's configuration on the bad inputs of docs/reliability.md: motions with no or inverted
// amplitude, a start past the record's end, a spacing too fine for the machine (refused before counting).
#include <doctest/doctest.h>

#include <string>

#include "slosh/common/error.hpp"
#include "slosh/solver/simulation.hpp"

using slosh::solver::Excitation;
using slosh::solver::SimulationConfig;

namespace {
std::string error_of(const SimulationConfig& c) {
  try {
    c.validate();
    slosh::solver::count_particles(c);
  } catch (const slosh::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("excitation: a harmonic needs a positive amplitude and a frequency up to 100 Hz") {
  CHECK_THROWS_WITH_AS(
      Excitation::parse("harmonic:a0=0,f=0.4"),
      "motion 'harmonic:a0=0,f=0.4': a0 must be a positive amplitude (use 'none' for no motion)",
      slosh::InputError);
  CHECK_THROWS_AS(Excitation::parse("harmonic:a0=-0.02g,f=0.4"), slosh::InputError);
  CHECK_THROWS_AS(Excitation::parse("harmonic:a0=1e999g,f=0.4"), slosh::InputError);
  CHECK_THROWS_WITH_AS(Excitation::parse("harmonic:a0=0.02g,f=1e9"),
                       "motion 'harmonic:a0=0.02g,f=1e9': f must be a frequency in (0, 100] Hz",
                       slosh::InputError);
  CHECK(Excitation::parse("harmonic:a0=0.02g,f=100").frequency == 100.0);
}

TEST_CASE("config: --start at or past the end of the record is refused") {
  SimulationConfig c;
  c.dx = 0.2;
  slosh::TimeSeries a;
  a.dt = 0.01;
  a.values.assign(1001, 0.1);  // 10 s
  c.excitation = Excitation::from_record(a, "test");
  c.start = 1e6;
  CHECK(error_of(c) == "start: 1000000 s is at or past the end of the motion, which is 10 s long");
  c.start = 9.5;
  CHECK(error_of(c) == "(no error)");
}

TEST_CASE("config: a spacing whose liquid alone exceeds the machine's memory is refused before placement") {
  SimulationConfig c;
  c.dx = 1e-4;  // 1.8e13 liquid particles in the 3 m box at 2 m: counting them would take hours
  const std::string e = error_of(c);
  CHECK(e.find("dx: 0.0001 m would place about 1.8e+13 liquid particles") == 0);
  CHECK(e.find("use a larger dx") != std::string::npos);
}
