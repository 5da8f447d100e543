#pragma once
// A test case that cannot check what it names on this machine (missing data, a CPU without the feature)
// says why and exits 77: ctest reports it "Skipped", never "Passed" (see doctest_main.cpp).
#include <cstdio>
#include <cstdlib>
#include <string>

namespace slosh::test {

[[noreturn]] inline void skip_case(const std::string& why) {
  std::printf("SKIPPED: %s\n", why.c_str());
  std::fflush(stdout);
  std::_Exit(77);
}

}  // namespace slosh::test
