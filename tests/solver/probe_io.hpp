#pragma once
// Test helpers: read a probes/health CSV written by the solver, a unique scratch folder, a file's bytes.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace slosh::test {

/// Numeric rows of a CSV (lines starting with '#' and the column-name line are skipped).
inline std::vector<std::vector<double>> read_csv_rows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || (line[0] >= 'a' && line[0] <= 'z')) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::strtod(item.c_str(), nullptr));
    rows.push_back(v);
  }
  return rows;
}

inline std::vector<double> column(const std::vector<std::vector<double>>& rows, std::size_t c) {
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(r.at(c));
  return v;
}

inline std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("slosh-solver-test-" + std::to_string(static_cast<long>(::getpid())) + "-" + name);
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace slosh::test
