#include <doctest/doctest.h>

#include "slosh/common/tank.hpp"
#include "slosh/common/units.hpp"

using slosh::InputError;
using slosh::Tank;

TEST_CASE("tank spec: box and cylinder parse") {
  const Tank b = Tank::parse("box:L=3,B=2.5,H=3");
  CHECK(b.is_box());
  CHECK(b.length == 3.0);
  CHECK(b.width == 2.5);
  CHECK(b.height == 3.0);
  CHECK(b.half_extent_x() == 1.5);
  const Tank c = Tank::parse("cylinder:R=1.744,H=3");
  CHECK_FALSE(c.is_box());
  CHECK(c.radius == doctest::Approx(1.744));
  CHECK(Tank::parse("cyl:D=3.488,H=3").radius == doctest::Approx(1.744));
  CHECK(Tank::parse(b.spec()).width == 2.5);
}

TEST_CASE("tank spec: bad input is rejected with the key named") {
  CHECK_THROWS_AS(Tank::parse("box:L=3,B=3"), InputError);
  CHECK_THROWS_AS(Tank::parse("box:L=3,B=3,H=3,Q=1"), InputError);
  CHECK_THROWS_AS(Tank::parse("box:L=-3,B=3,H=3"), InputError);
  CHECK_THROWS_AS(Tank::parse("sphere:R=1"), InputError);
  CHECK_THROWS_AS(Tank::parse("box:L=abc,B=3,H=3"), InputError);
  CHECK_THROWS_AS(Tank::parse("box:L=inf,B=3,H=3"), InputError);
  CHECK_THROWS_AS(Tank::parse("cylinder:R=nan,H=3"), InputError);
  try {
    Tank::parse("box:L=3,B=3,H=3,Q=1");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("'Q'") != std::string::npos);
  }
}

TEST_CASE("tank spec: sizes outside 1 mm .. 1 km are typos, not tanks") {
  CHECK_THROWS_WITH_AS(Tank::parse("box:L=1e-300,B=3,H=3"),
                       "tank 'box:L=1e-300,B=3,H=3': L = 1e-300 m is outside 0.001 to 1000 m", InputError);
  CHECK_THROWS_WITH_AS(Tank::parse("cylinder:R=1e300,H=3"),
                       "tank 'cylinder:R=1e+300,H=3': R = 1e+300 m is outside 0.001 to 1000 m", InputError);
  CHECK_NOTHROW(Tank::parse("box:L=0.001,B=1000,H=1"));
}

TEST_CASE("tank fill: at or above the roof is rejected") {
  const Tank b = Tank::parse("box:L=3,B=3,H=3");
  CHECK_NOTHROW(b.validate_fill(2.85));
  CHECK_THROWS_AS(b.validate_fill(3.0), InputError);
  CHECK_THROWS_AS(b.validate_fill(3.5), InputError);
  CHECK_THROWS_AS(b.validate_fill(0.0), InputError);
}

TEST_CASE("units: accelerations with suffixes") {
  CHECK(slosh::parse_acceleration("0.6g") == doctest::Approx(0.6 * 9.81));
  CHECK(slosh::parse_acceleration("300gal") == doctest::Approx(3.0));
  CHECK(slosh::parse_acceleration("2.5") == doctest::Approx(2.5));
  CHECK_THROWS_AS(slosh::parse_acceleration("fast"), InputError);
  CHECK_THROWS_AS(slosh::parse_acceleration("1furlong"), InputError);
}
