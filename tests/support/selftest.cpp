// Cases for the test main's own check (check_test_main.cmake): a skip-decorated case must not run when
// ctest selects it alone, and must run under --no-skip. Its body exits 3 so that running it is visible.
#include <cstdlib>

#include <doctest/doctest.h>

TEST_CASE("selftest: a skip-decorated case" * doctest::skip()) { std::exit(3); }

TEST_CASE("selftest: a plain case") { CHECK(1 + 1 == 2); }
