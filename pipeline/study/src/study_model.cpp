// Study value types: validation, JSON form (the hashed inputs), lookups.
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "settings.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/units.hpp"
#include "slosh/pipeline/study.hpp"
#include "slosh/spectra/spectrum_io.hpp"

namespace slosh::pipeline {
using json = nlohmann::json;

void SynthRecipe::validate(const std::string& w) const {
  if (!(magnitude >= 3.0 && magnitude <= 8.5)) throw InputError(w + ".magnitude: must be in [3, 8.5]");
  if (!(distance_km > 0.0 && distance_km <= 70.0))
    throw InputError(w + ".distance_km: must be in (0, 70] km (G(R) = 1/R holds to 70 km, docs/spectra.md)");
  if (!(stress_drop_bar > 0.0)) throw InputError(w + ".stress_drop_bar: must be positive");
  if (!(kappa_s >= 0.0 && kappa_s < 1.0)) throw InputError(w + ".kappa_s: must be in [0, 1) s");
  if (!(dt > 0.0 && dt <= 0.05)) throw InputError(w + ".dt: must be in (0, 0.05] s");
  if (!(duration >= 0.0)) throw InputError(w + ".duration: must be >= 0 s");
}

json SynthRecipe::to_json() const {
  return {{"magnitude", magnitude},
          {"distance_km", distance_km},
          {"stress_drop_bar", stress_drop_bar},
          {"kappa_s", kappa_s},
          {"seed", seed},
          {"dt", dt},
          {"duration", duration}};
}

std::string SynthRecipe::describe() const {
  return fmt::format(
      "synthetic (stochastic point source, Boore 2003): M {}, R {} km, stress drop {} bar, kappa0 {} s, seed "
      "{}",
      magnitude, distance_km, stress_drop_bar, kappa_s, seed);
}

std::string fill_percent(const Tank& tank, double fill) {
  return fmt::format("{}", static_cast<int>(std::lround(100.0 * fill / tank.height)));
}

namespace {
bool safe_name(const std::string& n) {
  if (n.empty()) return false;
  for (unsigned char c : n)
    if (!(std::isalnum(c) || c == '_')) return false;
  return true;
}
}  // namespace

std::string Study::at_key(const std::string& key) const {
  const auto it = origins.find(key);
  const std::string fname = file.empty() ? std::string("study") : file.filename().string();
  if (it == origins.end()) return fmt::format("{}: {} (default)", fname, key);
  return fmt::format("{}: {}", it->second, key);
}

namespace {

/// Fill depths of one list: each valid for every tank, none twice, none sharing a percent label.
void validate_fills(const Study& s, const std::vector<double>& fills, const std::string& key) {
  for (std::size_t i = 0; i < fills.size(); ++i) {
    for (const auto& t : s.tanks) {
      try {
        t.tank.validate_fill(fills[i]);
      } catch (const InputError& e) {
        throw InputError(
            fmt::format("{}[{}]: {} (tank '{}', line {})", s.at_key(key), i, e.what(), t.name, t.line));
      }
      for (std::size_t j = 0; j < i; ++j)
        if (fill_percent(t.tank, fills[j]) == fill_percent(t.tank, fills[i]))
          throw InputError(fmt::format(
              "{}: {} m and {} m are both {} % of tank '{}' (each fill must be a different percent: it names "
              "the case)",
              s.at_key(key), fills[j], fills[i], fill_percent(t.tank, fills[i]), t.name));
    }
  }
}

}  // namespace

void Study::validate() const {
  const std::string fname = file.empty() ? std::string("study") : file.filename().string();
  if (tanks.empty()) throw InputError(fname + ": no [[tank]] given");
  if (motions.empty()) throw InputError(fname + ": no [[motion]] given");
  if (case_fills.empty()) throw InputError(at_key("fills.cases") + ": give at least one fill depth (m)");
  std::set<std::string> names;
  for (const auto& t : tanks) {
    const std::string w = fmt::format("{}:{}: [[tank]] '{}'", fname, t.line, t.name);
    if (!safe_name(t.name)) throw InputError(fmt::format("{}: name: use letters, digits and _ only", w));
    if (!names.insert(t.name).second) throw InputError(fmt::format("{}: name given twice", w));
    if (solver.config.dim == 2 && !t.tank.is_box())
      throw InputError(fmt::format("{} = 2 is the x-z slice of a box; tank '{}' (line {}) is a cylinder",
                                   at_key("solver.dim"), t.name, t.line));
  }
  validate_fills(*this, case_fills, "fills.cases");
  validate_fills(*this, period_fills, "fills.periods");
  names.clear();
  for (const auto& m : motions) {
    const std::string w = fmt::format("{}:{}: [[motion]] '{}'", fname, m.line, m.name);
    if (!safe_name(m.name)) throw InputError(fmt::format("{}: name: use letters, digits and _ only", w));
    if (!names.insert(m.name).second) throw InputError(fmt::format("{}: name given twice", w));
    if (m.file.empty() == !m.synth.has_value())
      throw InputError(w + ": give exactly one of file = \"NAME\" or synth = { ... }");
    if (m.fallback && m.synth) throw InputError(w + ": fallback only applies to a file motion");
    if (!m.units.empty()) {
      try {
        parse_accel_unit(m.units);
      } catch (const InputError& e) {
        throw InputError(fmt::format("{}: units: {}", w, e.what()));
      }
    }
    if (m.synth) m.synth->validate(w + ": synth");
    if (m.fallback) m.fallback->validate(w + ": fallback.synth");
  }
  validate_settings();
}

void Study::validate_settings() const {
  auto fail = [&](const char* key, const std::string& what) {
    throw InputError(fmt::format("{}: {}", at_key(key), what));
  };
  if (processing.scale_pga != "none") {
    double pga = 0.0;
    try {
      pga = parse_acceleration(processing.scale_pga);
    } catch (const InputError& e) {
      fail("processing.scale_pga", e.what());
    }
    if (!(pga > 0.0)) fail("processing.scale_pga", "must be positive or \"none\"");
  }
  if (processing.baseline != "none" && processing.baseline != "mean" && processing.baseline != "linear")
    fail("processing.baseline", "none, mean or linear");
  if (!(processing.spectrum_damping >= 0.0 && processing.spectrum_damping < 1.0))
    fail("processing.spectrum_damping", "fraction of critical in [0, 1)");
  try {
    spectra::parse_periods(processing.spectrum_periods);
  } catch (const InputError& e) {
    fail("processing.spectrum_periods", e.what());
  }
  if (processing.filter_low_hz < 0) fail("processing.filter_low_hz", "must be >= 0 (0 = off)");
  if (processing.filter_high_hz < 0) fail("processing.filter_high_hz", "must be >= 0 (0 = off)");
  if (analytic.modes < 1 || analytic.modes > 200) fail("analytic.modes", "1..200");
  if (!(analytic.damping >= 0.0 && analytic.damping < 1.0)) fail("analytic.damping", "in [0, 1)");
  if (solver.config.dim != 2 && solver.config.dim != 3) fail("solver.dim", "2 or 3");
  if (!(solver.config.dx > 0.0)) fail("solver.dx", "must be positive (m)");
  if (!(solver.probe_inset_h >= 1.0 && solver.probe_inset_h <= 10.0))
    fail("solver.probe_inset_h", "must be in [1, 10] smoothing lengths (default 2)");
  if (!(solver.window >= 0.0)) fail("solver.window", "must be >= 0 s (0 = the whole record)");
  if (solver.window_start != "auto") {
    char* end = nullptr;
    const double v = std::strtod(solver.window_start.c_str(), &end);
    if (solver.window_start.empty() || *end != '\0' || !(v >= 0.0) || !std::isfinite(v))
      fail("solver.window_start", "\"auto\" or seconds >= 0");
  }
  if (!(solver.config.output_dt > 0.0)) fail("solver.output_dt", "must be positive (s)");
  for (double t : solver.pressure_times)
    if (!(t >= 0.0)) fail("solver.pressure_times", fmt::format("{} s must be >= 0", t));
  if (solver.concurrent_cases < 1) fail("solver.concurrent_cases", "at least 1");
  if (!(periods.free_decay_duration > 0.0)) fail("periods.free_decay_duration", "must be positive");
  if (!(periods.free_decay_amplitude > 0.0)) fail("periods.free_decay_amplitude", "must be positive (m)");
}

json Study::settings_json() const {
  json j = json::object();
  for (const auto& f : detail::fields()) j[f.key] = f.get(*this);
  json t = json::array();
  for (const auto& x : tanks) t.push_back({{"name", x.name}, {"label", x.label}, {"spec", x.tank.spec()}});
  j["tanks"] = t;
  json m = json::array();
  for (const auto& x : motions) {
    json e = {{"name", x.name}, {"label", x.label}, {"file", x.file}, {"units", x.units}, {"note", x.note}};
    if (x.synth) e["synth"] = x.synth->to_json();
    if (x.fallback) e["fallback"] = x.fallback->to_json();
    m.push_back(e);
  }
  j["motions"] = m;
  j["preset"] = preset;
  return j;
}

const TankSpec& Study::tank(const std::string& n) const {
  for (const auto& t : tanks)
    if (t.name == n) return t;
  throw InputError("no tank named '" + n + "'");
}

const MotionSpec& Study::motion(const std::string& n) const {
  for (const auto& m : motions)
    if (m.name == n) return m;
  throw InputError("no motion named '" + n + "'");
}

}  // namespace slosh::pipeline
