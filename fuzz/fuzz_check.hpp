#pragma once
// Shared by the fuzz targets: an invariant check that aborts (libFuzzer then saves the input as a crash).
// A parser may reject any input with slosh::InputError; any other exception, a crash, a sanitizer report,
// a hang or a result breaking FUZZ_CHECK is a defect.
#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(cond)                                                                       \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "fuzz invariant failed at %s:%d: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)

namespace slosh::fuzz {
/// The input as text.
inline std::string text(const unsigned char* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}
}  // namespace slosh::fuzz
