#pragma once
// Internal: the per-format readers behind read_record(). Each returns raw values in the file's units.
#include <optional>
#include <string>
#include <vector>

#include "slosh/common/units.hpp"

namespace slosh::spectra::detail {

struct RawRecord {
  std::vector<double> values;      ///< in the file's units
  double dt = 0.0;                 ///< s; 0 when the file does not say
  std::optional<AccelUnit> units;  ///< from the header, if it says
  std::vector<std::string> header;
  std::string description;
  bool synthetic = false;
};

struct At2Header {
  std::size_t npts = 0;
  double dt = 0.0;
};

/// `NPTS=  16396, DT=   0.005 SEC`, `NPTS=  2000, DT= .02000 SEC` or `3930 0.00500 NPTS, DT`.
std::optional<At2Header> parse_at2_header_line(const std::string& line);

bool looks_like_smc(const std::vector<std::string>& lines);
/// Number of numeric columns of the first data line of a text file (comments '#', '%', '!' skipped).
std::size_t count_text_columns(const std::vector<std::string>& lines, const std::string& file);

RawRecord read_at2(const std::vector<std::string>& lines, const std::string& file);
RawRecord read_smc(const std::vector<std::string>& lines, const std::string& file);
RawRecord read_esm(const std::vector<std::string>& lines, const std::string& file);
RawRecord read_text_columns(const std::vector<std::string>& lines, const std::string& file,
                            std::optional<double> dt_option);

}  // namespace slosh::spectra::detail
