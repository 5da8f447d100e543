#pragma once
// Test helpers: a unique scratch folder, a file's bytes. The solver's CSVs are read by column name through
// slosh/pipeline/probes.hpp (read_probes, read_health).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "slosh/pipeline/probes.hpp"
#include "temp_files.hpp"

namespace slosh::test {

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  return fresh_path("solver-test-" + name);
}

}  // namespace slosh::test
