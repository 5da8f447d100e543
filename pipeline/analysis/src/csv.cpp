// CSV columns by name: the one reader of the tool's own numeric CSV outputs (probes, health, motions,
// spectra, the analytic time histories).
#include <algorithm>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/analysis.hpp"

namespace slosh::pipeline::analysis {

const std::vector<double>& Csv::col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return cols[i];
  throw IoError(fmt::format("{}: no column '{}'", path.string(), name));
}

bool Csv::has(const std::string& name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

Csv read_csv(const std::filesystem::path& path) {
  Csv c;
  c.path = path;
  std::size_t lineno = 0;
  for (const auto& line : read_lines(path)) {
    ++lineno;
    if (line.empty()) continue;
    if (line[0] == '#') {
      c.comments.push_back(line);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (c.header.empty()) {
      c.header = cells;
      c.cols.assign(cells.size(), {});
      continue;
    }
    if (cells.size() != c.header.size())
      throw IoError(where(path.string(), lineno,
                          fmt::format("{} cells, header has {}", cells.size(), c.header.size())));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (end == cells[i].c_str())
        throw IoError(where(path.string(), lineno, "'" + cells[i] + "' is not a number"));
      c.cols[i].push_back(v);
    }
  }
  if (c.header.empty()) throw IoError(path.string() + ": empty CSV");
  return c;
}

}  // namespace slosh::pipeline::analysis
