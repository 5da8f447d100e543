#pragma once
// File helpers: read a text file into lines (LF, CRLF and CR CR LF all accepted), and write a file
// atomically (temporary name in the same folder, then rename) so a failure never leaves a
// half-written output in place of a good one.
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "slosh/common/error.hpp"

namespace slosh {

inline std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("{}: cannot open for reading", path.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Splits on '\n' and strips any trailing '\r' (CRLF, CR CR LF); a lone-CR file is split on '\r'.
inline std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  const bool has_lf = text.find('\n') != std::string::npos;
  const char sep = has_lf ? '\n' : '\r';
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(sep, start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    while (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

inline std::vector<std::string> read_lines(const std::filesystem::path& path) {
  return split_lines(read_text_file(path));
}

/// Writes via `writer(ostream&)` to PATH.tmp.<pid> then renames over PATH.
inline void write_file_atomic(const std::filesystem::path& path,
                              const std::function<void(std::ostream&)>& writer, bool binary = false) {
  namespace fs = std::filesystem;
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw IoError(fmt::format("{}: cannot open for writing", tmp.string()));
    writer(out);
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw IoError(fmt::format("{}: write failed", path.string()));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(fmt::format("{}: cannot rename into place: {}", path.string(), ec.message()));
  }
}

inline void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  write_file_atomic(path, [&](std::ostream& o) { o << text; });
}

}  // namespace slosh
