#pragma once
// A test case that cannot check what it names on this machine (missing data, a CPU without the feature)
// says why and exits 77: ctest reports it "Skipped", never "Passed" (see doctest_main.cpp).
#include <cstdio>
#include <cstdlib>
#include <string>

namespace slosh::test {

/// Whether a check of this process has failed so far (doctest_main.cpp).
bool any_check_failed();

/// Exits 77 (skipped); 1 if a check had already failed, so that a failure is never reported as a skip.
[[noreturn]] inline void skip_case(const std::string& why) {
  if (any_check_failed()) {
    std::printf("FAILED before the skip (%s): the case fails\n", why.c_str());
    std::fflush(stdout);
    std::_Exit(1);
  }
  std::printf("SKIPPED: %s\n", why.c_str());
  std::fflush(stdout);
  std::_Exit(77);
}

}  // namespace slosh::test
