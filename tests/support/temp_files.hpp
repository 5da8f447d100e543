#pragma once
// Scratch files and folders for tests, removed at scope exit; names carry the process id so that tests
// running side by side (ctest -j) never share one.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "slosh/common/io.hpp"

namespace slosh::test {

/// TMPDIR/slosh-NAME-PID, removed with its contents if it exists (not created): for a folder that a command
/// under test creates, or that outlives the scope.
inline std::filesystem::path fresh_path(const std::string& name) {
  // fmt, not operator+: GCC 12 at -O2 warns -Wrestrict (a false positive) on the concatenation.
  const auto d = std::filesystem::temp_directory_path() / fmt::format("slosh-{}-{}", name, ::getpid());
  std::filesystem::remove_all(d);
  return d;
}

/// fresh_path(name), created empty (for a folder that outlives the scope; TempDir removes its own).
inline std::filesystem::path fresh_dir(const std::string& name) {
  auto d = fresh_path(name);
  std::filesystem::create_directories(d);
  return d;
}

/// A file with the given text, removed at scope exit.
struct TempFile {
  std::filesystem::path path;
  TempFile(const std::string& name, const std::string& text)
      : path(std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name)) {
    slosh::write_text_atomic(path, text);
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

/// An empty folder, removed with its contents at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) : path(fresh_path(name)) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path operator/(const std::string& rel) const { return path / rel; }
};

}  // namespace slosh::test
