#pragma once
// Rigid tank geometry: a box (L along the excitation x, width B, height H) or a vertical cylinder
// (radius R, height H), both with a flat roof at z = H. Spec strings: "box:L=3,B=3,H=3",
// "cylinder:R=1.744,H=3". Liquid depth (fill) is a separate number checked by validate_fill().
#include <cmath>
#include <map>
#include <string>
#include <string_view>

#include "slosh/common/error.hpp"
#include "slosh/common/key_values.hpp"
#include "slosh/common/units.hpp"

namespace slosh {

enum class TankShape { Box, Cylinder };

struct Tank {
  TankShape shape = TankShape::Box;
  double length = 3.0;  ///< box: inner length along x, m
  double width = 3.0;   ///< box: inner width along y, m
  double radius = 0.0;  ///< cylinder: inner radius, m
  double height = 3.0;  ///< inner height to the flat roof, m

  bool is_box() const { return shape == TankShape::Box; }
  /// Half the extent along x: L/2 for the box, R for the cylinder (the wall probe's |x|).
  double half_extent_x() const { return is_box() ? 0.5 * length : radius; }
  /// Plan area, m^2.
  double base_area() const { return is_box() ? length * width : kPi * radius * radius; }
  double liquid_mass(double depth, double rho = 1000.0) const { return rho * base_area() * depth; }

  /// The canonical spec string ("box:L=3,B=3,H=3").
  std::string spec() const {
    if (is_box()) return fmt::format("box:L={},B={},H={}", length, width, height);
    return fmt::format("cylinder:R={},H={}", radius, height);
  }
  /// A short name for file names ("box-L3-B3-H3").
  std::string slug() const {
    std::string s = is_box() ? fmt::format("box-L{}-B{}-H{}", length, width, height)
                             : fmt::format("cyl-R{}-H{}", radius, height);
    for (auto& c : s)
      if (c == '.') c = 'p';
    return s;
  }

  /// Sizes accepted, m: from a 1 mm model to a 1 km reservoir; anything outside is a typo in units.
  static constexpr double kMinSize = 1e-3, kMaxSize = 1e3;

  void validate() const {
    for (double v : {length, width, radius, height})
      if (!std::isfinite(v)) throw InputError(fmt::format("tank '{}': sizes must be finite numbers", spec()));
    auto check = [&](const char* key, double v) {
      if (!(v > 0.0)) throw InputError(fmt::format("tank '{}': {} must be positive", spec(), key));
      if (v < kMinSize || v > kMaxSize)
        throw InputError(
            fmt::format("tank '{}': {} = {} m is outside {} to {} m", spec(), key, v, kMinSize, kMaxSize));
    };
    check("H", height);
    if (is_box()) {
      check("L", length);
      check("B", width);
    } else {
      check("R", radius);
    }
  }

  /// A fill depth must be positive and below the roof (a full tank has no free surface to slosh).
  void validate_fill(double depth) const {
    if (!(depth > 0.0) || !std::isfinite(depth))
      throw InputError(fmt::format("fill depth {} m must be positive", depth));
    if (depth >= height)
      throw InputError(fmt::format("fill depth {} m is at or above the roof of tank '{}' (H = {} m)", depth,
                                   spec(), height));
  }

  /// Parses "box:L=3,B=3,H=3" or "cylinder:R=1.744,H=3" (also "cyl:", D= instead of R=).
  static Tank parse(std::string_view text) {
    const auto colon = text.find(':');
    if (colon == std::string_view::npos)
      throw InputError(
          fmt::format("tank spec '{}': expected box:L=..,B=..,H=.. or cylinder:R=..,H=..", text));
    const std::string kind(text.substr(0, colon));
    Tank t;
    if (kind == "box" || kind == "rect" || kind == "rectangular")
      t.shape = TankShape::Box;
    else if (kind == "cylinder" || kind == "cyl" || kind == "circular")
      t.shape = TankShape::Cylinder;
    else
      throw InputError(fmt::format("tank spec '{}': unknown shape '{}' (box or cylinder)", text, kind));

    std::map<std::string, double> kv;
    const std::string what = fmt::format("tank spec '{}'", text);
    for (const auto& [key, val] : split_key_values(text.substr(colon + 1), what)) {
      char* end = nullptr;
      const double v = std::strtod(val.c_str(), &end);
      if (val.empty() || *end != '\0')
        throw InputError(fmt::format("{}: value of '{}' is not a number", what, key));
      kv[key] = v;
    }
    auto take = [&](const char* key, bool required, double& out) {
      auto it = kv.find(key);
      if (it == kv.end()) {
        if (required) throw InputError(fmt::format("tank spec '{}': missing {}=", text, key));
        return false;
      }
      out = it->second;
      kv.erase(it);
      return true;
    };
    if (t.is_box()) {
      take("L", true, t.length);
      take("B", true, t.width);
      take("H", true, t.height);
    } else {
      double d = 0.0;
      if (!take("R", false, t.radius)) {
        if (!take("D", false, d)) throw InputError(fmt::format("tank spec '{}': missing R= (or D=)", text));
        t.radius = 0.5 * d;
      }
      take("H", true, t.height);
      t.length = 2.0 * t.radius;
      t.width = 2.0 * t.radius;
    }
    if (!kv.empty())
      throw InputError(fmt::format("tank spec '{}': unknown key '{}' (box: L, B, H; cylinder: R or D, H)",
                                   text, kv.begin()->first));
    t.validate();
    return t;
  }
};

}  // namespace slosh
