#pragma once
// Internal helpers for the record readers: number scanning that accepts Fortran E-format values that
// touch each other ("1.1365572E-02-5.7981615E-03"), upper-casing, and unit detection from header text.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slosh/common/error.hpp"
#include "slosh/common/units.hpp"

namespace slosh::spectra::detail {

inline std::string upper(std::string_view s) {
  std::string t(s);
  for (auto& c : t) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return t;
}

inline std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return std::string(s.substr(a, b - a));
}

inline bool is_sep(char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\v' || c == '\f'; }

/// Length of the number starting at s[i] (sign, digits, '.', exponent E/D), 0 if none.
inline std::size_t number_length(std::string_view s, std::size_t i) {
  std::size_t j = i;
  if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
  std::size_t digits = 0;
  while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j, ++digits;
  if (j < s.size() && s[j] == '.') {
    ++j;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j, ++digits;
  }
  if (digits == 0) return 0;
  if (j < s.size() && (s[j] == 'e' || s[j] == 'E' || s[j] == 'd' || s[j] == 'D')) {
    std::size_t k = j + 1;
    if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
    std::size_t ed = 0;
    while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k, ++ed;
    if (ed > 0) j = k;
  }
  return j - i;
}

/// The value of a complete number token (Fortran D exponents read as E); nullopt if `tok` is not one
/// number as a whole ("0.02.5", "1e", "") or its value is not a finite double ("1e999").
inline std::optional<double> parse_number(std::string_view tok) {
  if (tok.empty() || number_length(tok, 0) != tok.size()) return std::nullopt;
  std::string t(tok);
  for (auto& c : t)
    if (c == 'd' || c == 'D') c = 'E';
  const double v = std::strtod(t.c_str(), nullptr);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

/// Appends every number of `line` to `out`. Numbers are separated by blanks, commas, semicolons, or
/// touch when the next one starts with a sign. Returns the first offending token (empty if all numeric);
/// a number too large for a double ("1e999") is an offending token too.
inline std::string scan_numbers(std::string_view line, std::vector<double>& out) {
  std::size_t i = 0;
  while (i < line.size()) {
    if (is_sep(line[i])) {
      ++i;
      continue;
    }
    const std::size_t n = number_length(line, i);
    const bool ends_ok =
        n > 0 && (i + n == line.size() || is_sep(line[i + n]) || line[i + n] == '-' || line[i + n] == '+');
    if (!ends_ok) {
      std::size_t e = i;
      while (e < line.size() && !is_sep(line[e])) ++e;
      return std::string(line.substr(i, e - i));
    }
    const auto v = parse_number(line.substr(i, n));
    if (!v) return std::string(line.substr(i, n));
    out.push_back(*v);
    i += n;
  }
  return {};
}

/// Whether an offending token of scan_numbers() is a number out of a double's range ("1e999").
inline bool is_overflowing_number(std::string_view bad) {
  return !bad.empty() && number_length(bad, 0) == bad.size();
}

/// Numbers of a data line, or InputError "file:line: non-numeric token 'x'".
inline void numbers_or_throw(std::string_view line, std::vector<double>& out, const std::string& file,
                             std::size_t lineno) {
  const std::string bad = scan_numbers(line, out);
  if (bad.empty()) return;
  if (is_overflowing_number(bad))
    throw InputError(where(file, lineno, fmt::format("value '{}' is not a finite number", bad)));
  throw InputError(where(file, lineno, fmt::format("non-numeric token '{}'", bad)));
}

/// Whether `line` is only numbers (at least one), counting numbers too large for a double as numbers
/// (so that a data line holding "1e999" is read as data and rejected there, not taken for a header).
inline bool all_numeric(std::string_view line) {
  std::vector<double> v;
  const std::string bad = scan_numbers(line, v);
  return bad.empty() ? !v.empty() : is_overflowing_number(bad);
}

/// Acceleration units named in free header text ("UNITS OF G", "(g)", "cm/s^2", "gal"), if any.
inline std::optional<AccelUnit> units_in_text(std::string_view text) {
  const std::string t = upper(text);
  auto has = [&](const char* s) { return t.find(s) != std::string::npos; };
  if (has("CM/S") || has("CM/SEC") || has("GAL)") || has("UNITS OF GAL") || has("CM S-2") || has("CM*S"))
    return AccelUnit::CmPerS2;
  if (has("M/S") || has("M/SEC") || has("M S-2")) return AccelUnit::MPerS2;
  if (has("UNITS OF G") || has("(G)") || has("IN G ") || has("UNITS: G") || has("[G]") || has("(G UNITS)"))
    return AccelUnit::G;
  return std::nullopt;
}

}  // namespace slosh::spectra::detail
