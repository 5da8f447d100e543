#pragma once
// File helpers: read a text file into lines (LF, CRLF and CR CR LF all accepted), and write a file
// atomically (temporary name in the same folder, then rename) so a failure never leaves a
// half-written output in place of a good one.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "slosh/common/error.hpp"

namespace slosh {

/// What a non-regular path is, for messages ("a directory", "a FIFO", "a device").
inline std::string file_kind(std::filesystem::file_type t) {
  using std::filesystem::file_type;
  switch (t) {
    case file_type::directory:
      return "a directory";
    case file_type::fifo:
      return "a FIFO";
    case file_type::character:
    case file_type::block:
      return "a device";
    case file_type::socket:
      return "a socket";
    case file_type::not_found:
      return "missing";
    default:
      return "a special file";
  }
}

/// Throws InputError unless `path` is an existing regular file (checked before opening: opening a FIFO
/// blocks, and a device such as /dev/zero never ends) of at most `max_bytes`.
inline void require_regular_file(const std::filesystem::path& path,
                                 std::uintmax_t max_bytes = std::numeric_limits<std::uintmax_t>::max()) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec && st.type() != std::filesystem::file_type::not_found)  // a name too long, a loop of links, ...
    throw InputError(fmt::format("{}: cannot be read: {}", path.string(), ec.message()));
  if (st.type() == std::filesystem::file_type::not_found)
    throw InputError(fmt::format("{}: no such file", path.string()));
  if (st.type() != std::filesystem::file_type::regular)
    throw InputError(fmt::format("{}: not a regular file but {}", path.string(), file_kind(st.type())));
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw InputError(fmt::format("{}: {} bytes is larger than the {} bytes accepted for this kind of file",
                                 path.string(), size, max_bytes));
}

/// The whole file; InputError for anything but a regular file of at most `max_bytes`.
inline std::string read_text_file(const std::filesystem::path& path,
                                  std::uintmax_t max_bytes = std::numeric_limits<std::uintmax_t>::max()) {
  require_regular_file(path, max_bytes);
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

inline std::vector<std::string> read_lines(
    const std::filesystem::path& path,
    std::uintmax_t max_bytes = std::numeric_limits<std::uintmax_t>::max()) {
  return split_lines(read_text_file(path, max_bytes));
}

/// Writes via `writer(ostream&)` to PATH.tmp.<pid> then renames over PATH.
inline void write_file_atomic(const std::filesystem::path& path,
                              const std::function<void(std::ostream&)>& writer, bool binary = false) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!path.has_filename() || fs::is_directory(path, ec))
    throw IoError(fmt::format("{}: is a folder, not a file name (give e.g. {})", path.string(),
                              (path / "out.csv").lexically_normal().string()));
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  const fs::path tmp = path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw IoError(fmt::format("{}: cannot open for writing", tmp.string()));
    try {
      writer(out);
    } catch (...) {
      out.close();
      fs::remove(tmp, ec);
      throw;
    }
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      out.close();
      fs::remove(tmp, ec);
      throw IoError(fmt::format("{}: write failed: {}", path.string(), why));
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();  // before remove() reuses ec
    fs::remove(tmp, ec);
    throw IoError(fmt::format("{}: cannot rename into place: {}", path.string(), why));
  }
}

inline void write_text_atomic(const std::filesystem::path& path, const std::string& text) {
  write_file_atomic(path, [&](std::ostream& o) { o << text; });
}

}  // namespace slosh
