#pragma once
// Internal: the per-format readers behind read_record(). Each returns raw values in the file's units.
#include <optional>
#include <string>
#include <vector>

#include "slosh/common/units.hpp"

namespace slosh::spectra::detail {

/// The sample intervals accepted, s. Strong-motion records are sampled at 20 to 1000 samples per second;
/// an interval outside 1 microsecond .. 10 s is a corrupt header (and would overflow durations or
/// sub-step counts downstream).
inline constexpr double kMinDt = 1e-6, kMaxDt = 10.0;

/// InputError "file:line: KEY = dt s is outside [kMinDt, kMaxDt] s" unless dt is in range.
void check_dt_range(double dt, const std::string& file, std::size_t line, const std::string& key);

struct RawRecord {
  std::vector<double> values;      ///< in the file's units
  double dt = 0.0;                 ///< s; 0 when the file does not say
  std::optional<AccelUnit> units;  ///< from the header, if it says
  std::vector<std::string> header;
  std::string description;
  bool synthetic = false;
};

/// The NPTS and DT fields of an AT2 header line as written (checked by read_at2).
struct At2Header {
  std::string npts, dt;
};

/// `NPTS=  16396, DT=   0.005 SEC`, `NPTS=  2000, DT= .02000 SEC` or `3930 0.00500 NPTS, DT` (a Fortran
/// `DT= .2000D-01` too). Recognises the line only; the values are checked when the file is read.
std::optional<At2Header> parse_at2_header_line(const std::string& line);

/// The most values lines[first..] can hold: every value takes at least one character and a separator.
std::size_t max_values(const std::vector<std::string>& lines, std::size_t first);

bool looks_like_smc(const std::vector<std::string>& lines);
/// Number of numeric columns of the first data line of a text file (comments '#', '%', '!' skipped).
std::size_t count_text_columns(const std::vector<std::string>& lines, const std::string& file);

RawRecord read_at2(const std::vector<std::string>& lines, const std::string& file);
RawRecord read_smc(const std::vector<std::string>& lines, const std::string& file);
RawRecord read_esm(const std::vector<std::string>& lines, const std::string& file);
RawRecord read_text_columns(const std::vector<std::string>& lines, const std::string& file,
                            std::optional<double> dt_option);

}  // namespace slosh::spectra::detail
