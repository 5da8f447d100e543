// The per-format readers (see record_formats.hpp). Errors name the file and the 1-based line.
#include "record_formats.hpp"

#include <cmath>

#include "parse_util.hpp"
#include "slosh/common/error.hpp"

namespace slosh::spectra::detail {

void check_dt_range(double dt, const std::string& file, std::size_t line, const std::string& key) {
  if (!(dt >= kMinDt && dt <= kMaxDt))
    throw InputError(where(file, line,
                           fmt::format("{} = {} s is outside the sample intervals accepted, {} to {} s", key,
                                       dt, kMinDt, kMaxDt)));
}

std::size_t max_values(const std::vector<std::string>& lines, std::size_t first) {
  std::size_t bytes = 0;
  for (std::size_t i = first; i < lines.size(); ++i) bytes += lines[i].size() + 1;
  return bytes / 2 + 1;
}

namespace {

void check_count(std::size_t declared, std::size_t found, const std::string& file, std::size_t line,
                 const char* key) {
  if (declared != found)
    throw InputError(
        where(file, line,
              fmt::format("header declares {} = {} but the file holds {} values", key, declared, found)));
}

/// Reads every number from lines[first..] (1-based line numbers in errors).
std::vector<double> read_values(const std::vector<std::string>& lines, std::size_t first,
                                const std::string& file, std::size_t expect = 0) {
  std::vector<double> v;
  v.reserve(expect);
  for (std::size_t i = first; i < lines.size(); ++i) numbers_or_throw(lines[i], v, file, i + 1);
  return v;
}

/// A count field ("NPTS", "NDATA") as a whole non-negative integer no larger than `bound`.
std::size_t count_field(const std::string& text, std::size_t bound, const std::string& file, std::size_t line,
                        const char* key) {
  const auto v = parse_number(text);
  if (!v || *v < 0.0 || *v != std::floor(*v) || text.find_first_of(".eEdD") != std::string::npos)
    throw InputError(where(file, line, fmt::format("{} = '{}' is not a whole number of samples", key, text)));
  if (*v > static_cast<double>(bound))
    throw InputError(
        where(file, line,
              fmt::format("{} = {} but the rest of the file can hold at most {} values", key, text, bound)));
  return static_cast<std::size_t>(*v);
}

/// A sample interval field: a number in [kMinDt, kMaxDt] s.
double dt_field(const std::string& text, const std::string& file, std::size_t line, const char* key) {
  const auto v = parse_number(text);
  if (!v) throw InputError(where(file, line, fmt::format("{} = '{}' is not a number", key, text)));
  if (!(*v > 0.0))
    throw InputError(
        where(file, line, fmt::format("{} = {} s: the sample interval must be positive", key, text)));
  check_dt_range(*v, file, line, key);
  return *v;
}

bool is_int_line(const std::string& s, std::size_t n) {
  std::vector<double> v;
  if (!scan_numbers(s, v).empty() || v.size() != n) return false;
  for (double x : v)
    if (x != std::floor(x)) return false;
  return s.find('.') == std::string::npos;
}

bool is_comment(const std::string& s) {
  const std::string t = trim(s);
  return !t.empty() && (t[0] == '#' || t[0] == '%' || t[0] == '!');
}

}  // namespace

RawRecord read_at2(const std::vector<std::string>& lines, const std::string& file) {
  RawRecord r;
  std::size_t hline = 0;
  std::optional<At2Header> h;
  for (; hline < std::min<std::size_t>(lines.size(), 6) && !h; ++hline)
    h = parse_at2_header_line(lines[hline]);
  if (!h) throw InputError(where(file, 0, "no 'NPTS= .., DT= ..' line in the first 6 lines (PEER AT2)"));
  // hline is now the index of the first data line (the one after NPTS/DT).
  for (std::size_t i = 0; i < hline; ++i) r.header.push_back(trim(lines[i]));
  if (r.header.size() >= 2) r.description = r.header[1];
  std::string text;
  for (std::size_t i = 0; i + 1 < hline; ++i) text += lines[i] + "\n";
  const std::string u = upper(text);
  if (u.find("VELOCITY") != std::string::npos || u.find("DISPLACEMENT") != std::string::npos)
    throw InputError(where(file, 3, "header describes a velocity or displacement series, not acceleration"));
  r.units = units_in_text(text);
  r.dt = dt_field(h->dt, file, hline, "DT");
  const std::size_t npts = count_field(h->npts, max_values(lines, hline), file, hline, "NPTS");
  r.values = read_values(lines, hline, file, npts);
  check_count(npts, r.values.size(), file, hline, "NPTS");
  return r;
}

bool looks_like_smc(const std::vector<std::string>& lines) {
  // 11 text lines, then 6 lines of 8 integers (the integer header), then 10 lines of 5 reals.
  if (lines.size() < 27) return false;
  for (std::size_t i = 11; i < 17; ++i)
    if (!is_int_line(lines[i], 8)) return false;
  std::vector<double> v;
  for (std::size_t i = 17; i < 27; ++i)
    if (!scan_numbers(lines[i], v).empty()) return false;
  return v.size() == 50;
}

RawRecord read_smc(const std::vector<std::string>& lines, const std::string& file) {
  // USGS SMC (Open-File Report 95-xxx layout, as described in spectra-reference/PROVENANCE.md):
  // integer header #16 = number of comment lines, #17 = number of samples; real header #2 = samples/s.
  // Null values: -32768 (integers), 1.7E+38 (reals). SMC stores acceleration in cm/s^2.
  RawRecord r;
  if (lines.size() < 27)
    throw InputError(where(file, lines.size(), "file ends inside the SMC header (27 lines)"));
  for (std::size_t i = 0; i < 11; ++i) r.header.push_back(trim(lines[i]));
  std::vector<double> ints, reals;
  for (std::size_t i = 11; i < 17; ++i) numbers_or_throw(lines[i], ints, file, i + 1);
  for (std::size_t i = 17; i < 27; ++i) numbers_or_throw(lines[i], reals, file, i + 1);
  if (ints.size() < 17 || reals.size() < 2)
    throw InputError(where(file, 12, "integer or real header shorter than the SMC layout (6 x 8, 10 x 5)"));
  if (!(ints[15] >= 0.0) || ints[15] > static_cast<double>(lines.size()))
    throw InputError(where(file, 13,
                           fmt::format("integer header #16: {} comment lines, but the file has {} lines",
                                       ints[15], lines.size())));
  const std::size_t first = 27 + static_cast<std::size_t>(ints[15]);
  if (first > lines.size()) throw InputError(where(file, lines.size(), "file ends inside the comment lines"));
  const std::size_t bound = max_values(lines, first);
  if (!(ints[16] > 0.0) || ints[16] > static_cast<double>(bound))
    throw InputError(
        where(file, 13,
              fmt::format("integer header #17: NPTS = {} but the rest of the file can hold 1 to {} "
                          "values",
                          ints[16], bound)));
  const auto npts = static_cast<std::size_t>(ints[16]);
  const double sps = reals[1];
  if (!(sps >= 1.0 / kMaxDt) || sps > 1e30)
    throw InputError(where(file, 18,
                           fmt::format("real header #2: sampling rate {} samples/s is missing or below "
                                       "{} samples/s",
                                       sps, 1.0 / kMaxDt)));
  std::string comments;
  for (std::size_t i = 27; i < first; ++i) {
    r.header.push_back(trim(lines[i]));
    comments += lines[i] + "\n";
    const std::string t = trim(lines[i]);
    if (r.description.empty() && t.size() > 1 && t[0] == '|' &&
        upper(t).find("DATABASE") == std::string::npos && trim(t.substr(1)).size() > 0)
      r.description = trim(t.substr(1));
  }
  // Values are cm/s^2 by the SMC definition; a PEA2SMC conversion says "scaled by the factor 0.981E+03"
  // (g -> cm/s^2), which confirms it. Any other explicit scale factor is reported in the header only.
  r.units = AccelUnit::CmPerS2;
  r.dt = 1.0 / sps;
  r.values = read_values(lines, first, file, npts);
  check_count(npts, r.values.size(), file, 13, "NPTS (integer header #17)");
  return r;
}

RawRecord read_esm(const std::vector<std::string>& lines, const std::string& file) {
  // ESM / ISESD ASCII: "KEY: value" header lines, then one value per line.
  RawRecord r;
  std::size_t i = 0;
  std::optional<std::size_t> ndata;
  std::size_t ndata_line = 0;
  std::string event, station, stream;
  for (; i < lines.size(); ++i) {
    const std::string t = trim(lines[i]);
    const auto colon = t.find(':');
    if (t.empty() || all_numeric(t)) break;
    if (colon == std::string::npos) throw InputError(where(file, i + 1, "expected 'KEY: value' header line"));
    r.header.push_back(t);
    const std::string key = upper(trim(t.substr(0, colon)));
    const std::string val = trim(t.substr(colon + 1));
    if (key == "NDATA")
      ndata = count_field(val, max_values(lines, i + 1), file, i + 1, "NDATA"), ndata_line = i + 1;
    else if (key == "SAMPLING_INTERVAL_S")
      r.dt = dt_field(val, file, i + 1, "SAMPLING_INTERVAL_S");
    else if (key == "UNITS") {
      try {
        r.units = parse_accel_unit(val);
      } catch (const InputError&) {
        throw InputError(where(file, i + 1, fmt::format("UNITS: '{}' is not an acceleration unit", val)));
      }
    } else if (key == "EVENT_NAME")
      event = val;
    else if (key == "STATION_CODE")
      station = val;
    else if (key == "STREAM")
      stream = val;
  }
  r.description = trim(fmt::format("{} {} {}", event, station, stream));
  if (!(r.dt > 0.0)) throw InputError(where(file, 0, "header has no SAMPLING_INTERVAL_S"));
  for (; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    std::vector<double> v;
    numbers_or_throw(lines[i], v, file, i + 1);
    if (v.size() != 1) throw InputError(where(file, i + 1, "expected one value per line"));
    r.values.push_back(v[0]);
  }
  if (ndata) check_count(*ndata, r.values.size(), file, ndata_line, "NDATA");
  return r;
}

std::size_t count_text_columns(const std::vector<std::string>& lines, const std::string& file) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (is_comment(lines[i]) || trim(lines[i]).empty()) continue;
    std::vector<double> v;
    if (!scan_numbers(lines[i], v).empty()) continue;  // a CSV column header such as "time,acc (g)"
    if (v.size() == 1 || v.size() == 2) return v.size();
    if (v.empty()) throw InputError(where(file, i + 1, "no values on this line (only separators)"));
    throw InputError(where(file, i + 1,
                           fmt::format("unrecognised record format: {} columns (expected 1 or 2, "
                                       "or a PEER/SMC/ESM header)",
                                       v.size())));
  }
  throw InputError(where(file, 0, "no numeric data found"));
}

}  // namespace slosh::spectra::detail
