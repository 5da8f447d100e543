// Record readers (docs/spectra.md "Record formats"): PEER AT2 (three header styles), the 4-line El Centro
// ("Peknold") style, USGS SMC, ESM/ISESD ASCII, two-column time/acceleration text or CSV, one column.
// Lines come from slosh::read_lines, which accepts LF, CRLF and CR CR LF.
#include <algorithm>
#include <cmath>
#include <regex>

#include "parse_util.hpp"
#include "record_formats.hpp"
#include "slosh/common/io.hpp"
#include "slosh/spectra/record.hpp"

namespace slosh::spectra {

std::string to_string(RecordFormat f) {
  switch (f) {
    case RecordFormat::PeerAt2:
      return "peer-at2";
    case RecordFormat::ElCentro4Line:
      return "elcentro-4line";
    case RecordFormat::Smc:
      return "usgs-smc";
    case RecordFormat::Esm:
      return "esm";
    case RecordFormat::TwoColumn:
      return "two-column";
    case RecordFormat::OneColumn:
      return "one-column";
  }
  return "?";
}

namespace detail {

std::optional<At2Header> parse_at2_header_line(const std::string& line) {
  const std::string u = upper(line);
  if (u.find("NPTS") == std::string::npos || u.find("DT") == std::string::npos) return std::nullopt;
  static const std::regex named(R"(NPTS\s*=\s*([-+0-9.eEdD]+)\s*,?\s*DT\s*=\s*([-+0-9.eEdD]+))");
  static const std::regex nga1(R"(^\s*([-+0-9.eEdD]+)\s+([-+0-9.eEdD]+)\s+NPTS\s*,?\s*DT)");
  std::smatch m;
  if (std::regex_search(u, m, named) || std::regex_search(u, m, nga1))
    return At2Header{m[1].str(), m[2].str()};
  return std::nullopt;
}

}  // namespace detail

namespace {

using detail::upper;

/// Detects the format from the first lines (content, not the file name).
RecordFormat detect(const std::vector<std::string>& lines, const std::string& file) {
  if (lines.empty()) throw InputError(where(file, 0, "file is empty"));
  if (detail::looks_like_smc(lines)) return RecordFormat::Smc;
  for (std::size_t i = 0; i < std::min<std::size_t>(lines.size(), 6); ++i) {
    if (detail::parse_at2_header_line(lines[i])) {
      // Data after a 4-line header: 8 values per line (8F10.5) is the El Centro style, else AT2.
      std::vector<double> v;
      if (i + 1 < lines.size()) detail::scan_numbers(lines[i + 1], v);
      return v.size() == 8 ? RecordFormat::ElCentro4Line : RecordFormat::PeerAt2;
    }
  }
  static const std::regex esm_key(R"(^\s*[A-Z][A-Z0-9_]*\s*:)");
  std::size_t esm_keys = 0;
  for (std::size_t i = 0; i < std::min<std::size_t>(lines.size(), 80); ++i) {
    if (std::regex_search(lines[i], esm_key)) {
      const std::string u = upper(lines[i]);
      if (u.find("SAMPLING_INTERVAL_S") != std::string::npos || u.find("NDATA") != std::string::npos)
        ++esm_keys;
    }
  }
  if (esm_keys >= 1) return RecordFormat::Esm;
  return detail::count_text_columns(lines, file) == 1 ? RecordFormat::OneColumn : RecordFormat::TwoColumn;
}

/// Applies the unit rule: --units overrides; else the header's; else an error naming the file.
void resolve_units(Record& r, std::optional<AccelUnit> header_units, const ReadOptions& opt) {
  if (opt.units) {
    r.file_units = *opt.units;
    r.units_from_header = false;
  } else if (header_units) {
    r.file_units = *header_units;
    r.units_from_header = true;
  } else {
    throw InputError(where(
        r.path.string(), 0,
        fmt::format("{} file gives no acceleration units: pass --units g|m/s2|cm/s2", to_string(r.format))));
  }
}

void check_dt(const Record& r, double header_dt, const ReadOptions& opt) {
  detail::check_dt_range(header_dt, r.path.string(), 0, "the sample interval");
  if (opt.dt && std::abs(*opt.dt - header_dt) > 1e-6 * header_dt)
    throw InputError(
        where(r.path.string(), 0,
              fmt::format("--dt {} s disagrees with the file's sample interval {} s", *opt.dt, header_dt)));
}

}  // namespace

Record read_record(const std::filesystem::path& path, const ReadOptions& options) {
  return parse_record(read_text_file(path, kMaxRecordBytes), path.string(), options);
}

Record parse_record(const std::string& text, const std::string& name, const ReadOptions& options,
                    std::optional<RecordFormat> format) {
  if (options.dt) detail::check_dt_range(*options.dt, "--dt", 0, "the sample interval");
  const auto lines = split_lines(text);
  const std::string& file = name;
  Record r;
  r.path = name;
  r.format = format ? *format : detect(lines, file);
  detail::RawRecord raw;
  switch (r.format) {
    case RecordFormat::PeerAt2:
    case RecordFormat::ElCentro4Line:
      raw = detail::read_at2(lines, file);
      break;
    case RecordFormat::Smc:
      raw = detail::read_smc(lines, file);
      break;
    case RecordFormat::Esm:
      raw = detail::read_esm(lines, file);
      break;
    case RecordFormat::TwoColumn:
    case RecordFormat::OneColumn:
      raw = detail::read_text_columns(lines, file, options.dt);
      break;
  }
  r.header = std::move(raw.header);
  r.description = std::move(raw.description);
  r.synthetic = raw.synthetic;
  resolve_units(r, raw.units, options);
  const double dt = raw.dt > 0.0 ? raw.dt : options.dt.value_or(0.0);
  if (!(dt > 0.0))
    throw InputError(where(file, 0, "one-column file: the sample interval is unknown, pass --dt S"));
  check_dt(r, dt, options);
  if (raw.values.size() < 2) throw InputError(where(file, 0, "record has fewer than 2 samples"));
  r.accel.dt = dt;
  r.accel.t0 = 0.0;
  r.accel.units = "m/s2";
  const double f = to_si_factor(r.file_units);
  r.accel.values.resize(raw.values.size());
  for (std::size_t i = 0; i < raw.values.size(); ++i) {
    r.accel.values[i] = raw.values[i] * f;
    if (!std::isfinite(r.accel.values[i]))
      throw InputError(where(file, 0,
                             fmt::format("sample {} = {} {} is too large to convert to m/s2", i + 1,
                                         raw.values[i], to_string(r.file_units))));
  }
  return r;
}

}  // namespace slosh::spectra
