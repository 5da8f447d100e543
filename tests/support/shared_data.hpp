#pragma once
// Locating the read-only data beside the repository (../shared/records, ../shared/spectra-reference).
// Override with the environment variable SLOSH_SHARED_DIR. When the folder is absent (a user's clone)
// a test calls require_shared(), which prints why and exits 77: ctest reports the test as skipped.
#include <filesystem>
#include <string>

#include "skip.hpp"

namespace slosh::test {

inline std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("SLOSH_SHARED_DIR"); env && *env) return env;
  return SLOSH_DEFAULT_SHARED_DIR;
}

/// Returns shared_dir()/rel, or exits 77 (skip) when it does not exist.
inline std::filesystem::path require_shared(const std::string& rel) {
  const auto p = shared_dir() / rel;
  if (!std::filesystem::exists(p))
    skip_case(p.string() +
              " not found (set SLOSH_SHARED_DIR to the folder holding records/ and "
              "spectra-reference/)");
  return p;
}

/// The repository root (for bundled data under data/).
inline std::filesystem::path source_dir() { return SLOSH_SOURCE_DIR; }

}  // namespace slosh::test
