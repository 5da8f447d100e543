// Plain text records: two columns (time s, acceleration) separated by blanks, commas or semicolons, or one
// column of accelerations with --dt. Comment lines start with '#', '%' or '!'; slosh's own motion files
// (write_motion_csv) carry "# units: m/s2", "# dt: 0.01", "# synthetic: true" lines, read back here. One
// non-numeric line before the data (a CSV column header such as "time,acc (g)") is allowed and is
// searched for units.
#include <cmath>

#include "parse_util.hpp"
#include "record_formats.hpp"
#include "slosh/common/error.hpp"

namespace slosh::spectra::detail {

namespace {

struct TextHeader {
  std::optional<AccelUnit> units;
  double dt = 0.0;
  bool synthetic = false;
  std::string description;
};

/// "# key: value" comment lines written by write_motion_csv (other comments are kept as text).
void parse_comment(const std::string& line, std::size_t lineno, const std::string& file, TextHeader& h) {
  std::string t = trim(line);
  t = trim(t.substr(1));
  const auto colon = t.find(':');
  if (colon == std::string::npos) return;
  const std::string key = upper(trim(t.substr(0, colon)));
  const std::string val = trim(t.substr(colon + 1));
  if (key == "UNITS") {
    try {
      h.units = parse_accel_unit(val);
    } catch (const InputError&) {
      throw InputError(where(file, lineno, fmt::format("units: '{}' is not an acceleration unit", val)));
    }
  } else if (key == "DT") {
    std::vector<double> v;
    if (!scan_numbers(val, v).empty() || v.size() != 1)
      throw InputError(where(file, lineno, fmt::format("dt: '{}' is not a number", val)));
    if (!(v[0] > 0.0)) throw InputError(where(file, lineno, fmt::format("dt: {} s must be positive", v[0])));
    h.dt = v[0];
  } else if (key == "SYNTHETIC") {
    h.synthetic = upper(val) == "TRUE" || upper(val) == "YES" || val == "1";
  } else if (key == "SOURCE" || key == "DESCRIPTION") {
    if (h.description.empty()) h.description = val;
  }
}

/// Checks t_i = t_0 + i dt; the tolerance 1e-3 dt admits times printed with ~6 significant digits.
double uniform_dt(const std::vector<double>& t, const std::vector<std::size_t>& line_of,
                  const std::string& file) {
  const std::size_t n = t.size();
  if (n < 2) throw InputError(where(file, 0, "record has fewer than 2 samples"));
  const double dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  if (!(dt > 0.0)) throw InputError(where(file, line_of[1], "time column does not increase"));
  for (std::size_t i = 1; i < n; ++i) {
    const double expect = t[0] + dt * static_cast<double>(i);
    if (std::abs(t[i] - expect) > 1e-3 * dt)
      throw InputError(
          where(file, line_of[i],
                fmt::format("time {} s breaks the uniform sampling (dt = {} s from the first and "
                            "last rows; expected {} s)",
                            t[i], dt, expect)));
  }
  return dt;
}

}  // namespace

RawRecord read_text_columns(const std::vector<std::string>& lines, const std::string& file,
                            std::optional<double> dt_option) {
  RawRecord r;
  TextHeader h;
  std::string free_text;
  std::vector<double> t, a;
  std::vector<std::size_t> line_of;
  std::size_t ncol = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string s = trim(lines[i]);
    if (s.empty()) continue;
    if (s[0] == '#' || s[0] == '%' || s[0] == '!') {
      r.header.push_back(s);
      parse_comment(s, i + 1, file, h);
      free_text += s + "\n";
      continue;
    }
    std::vector<double> v;
    const std::string bad = scan_numbers(s, v);
    if (!bad.empty()) {
      if (line_of.empty() && !is_overflowing_number(bad)) {
        r.header.push_back(s);  // column header line
        free_text += s + "\n";
        continue;
      }
      numbers_or_throw(s, v, file, i + 1);  // throws, naming the token
    }
    if (v.empty()) throw InputError(where(file, i + 1, "no values on this line (only separators)"));
    if (ncol == 0) ncol = v.size();
    if (v.size() != ncol)
      throw InputError(
          where(file, i + 1, fmt::format("{} values on this line, expected {}", v.size(), ncol)));
    if (ncol == 2) {
      t.push_back(v[0]);
      a.push_back(v[1]);
    } else {
      a.push_back(v[0]);
    }
    line_of.push_back(i + 1);
  }
  if (ncol != 1 && ncol != 2) throw InputError(where(file, 0, "expected one or two numeric columns"));
  r.units = h.units ? h.units : units_in_text(free_text);
  r.synthetic = h.synthetic;
  r.description = h.description;
  if (ncol == 2) {
    r.dt = uniform_dt(t, line_of, file);
    if (h.dt > 0.0 && std::abs(h.dt - r.dt) > 1e-6 * r.dt)
      throw InputError(
          where(file, 0, fmt::format("header dt {} s disagrees with the time column ({} s)", h.dt, r.dt)));
  } else {
    r.dt = h.dt > 0.0 ? h.dt : dt_option.value_or(0.0);
  }
  r.values = std::move(a);
  return r;
}

}  // namespace slosh::spectra::detail
