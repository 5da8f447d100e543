#pragma once
// Acceleration units and quantities with unit suffixes ("0.6g", "5.886m/s2", "300gal").
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>

#include "slosh/common/error.hpp"

namespace slosh {

/// Standard gravity used by the study (docs/study.md §2): 9.81 m/s^2.
inline constexpr double kGravity = 9.81;
inline constexpr double kPi = 3.14159265358979323846;

/// Units an acceleration record may be stored in.
enum class AccelUnit { G, MPerS2, CmPerS2 };

inline std::string_view to_string(AccelUnit u) {
  switch (u) {
    case AccelUnit::G:
      return "g";
    case AccelUnit::MPerS2:
      return "m/s2";
    case AccelUnit::CmPerS2:
      return "cm/s2";
  }
  return "?";
}

/// Factor converting a value in `u` to m/s^2.
inline double to_si_factor(AccelUnit u) {
  switch (u) {
    case AccelUnit::G:
      return kGravity;
    case AccelUnit::MPerS2:
      return 1.0;
    case AccelUnit::CmPerS2:
      return 0.01;
  }
  return 1.0;
}

/// Parses a unit name: g | m/s2 | m/s^2 | ms2 | cm/s2 | cm/s^2 | gal.
inline AccelUnit parse_accel_unit(std::string_view s) {
  std::string t(s);
  for (auto& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "g") return AccelUnit::G;
  if (t == "m/s2" || t == "m/s^2" || t == "ms2" || t == "m/s/s") return AccelUnit::MPerS2;
  if (t == "cm/s2" || t == "cm/s^2" || t == "gal" || t == "cms2" || t == "cm/s/s") return AccelUnit::CmPerS2;
  throw InputError(fmt::format("unknown acceleration unit '{}' (expected g, m/s2 or cm/s2)", s));
}

/// Parses an acceleration with optional unit suffix into m/s^2: "0.6g" -> 5.886, "2.5" -> 2.5 (SI).
inline double parse_acceleration(std::string_view s) {
  std::string str(s);
  char* end = nullptr;
  const double v = std::strtod(str.c_str(), &end);
  if (end == str.c_str() || !std::isfinite(v))
    throw InputError(fmt::format("'{}' is not an acceleration (examples: 0.6g, 5.886, 300gal)", s));
  std::string_view rest(end);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  if (rest.empty()) return v;
  return v * to_si_factor(parse_accel_unit(rest));
}

}  // namespace slosh
