// The Excitation value type; SimulationConfig::validate, to_json and result_json, read from the field table
// (config_fields.hpp).
#include <cmath>
#include <map>
#include <string>

#include "slosh/common/error.hpp"
#include "slosh/common/key_values.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::solver {

Excitation Excitation::none() { return Excitation{}; }

Excitation Excitation::harmonic(double a0_m_s2, double frequency_hz) {
  Excitation e;
  e.kind = Kind::Harmonic;
  e.a0 = a0_m_s2;
  e.frequency = frequency_hz;
  e.label = fmt::format("harmonic:a0={}m/s2,f={}", a0_m_s2, frequency_hz);
  return e;
}

Excitation Excitation::from_record(TimeSeries accel, std::string label) {
  Excitation e;
  e.kind = Kind::Record;
  e.record = std::move(accel);
  e.label = std::move(label);
  return e;
}

Excitation Excitation::parse(std::string_view text) {
  if (text == "none") return none();
  const std::string_view prefix = "harmonic:";
  if (text.substr(0, prefix.size()) != prefix)
    throw InputError(
        fmt::format("motion '{}': expected a record file, 'none' or 'harmonic:a0=0.02g,f=0.4'", text));
  auto kv = split_key_values(text.substr(prefix.size()), fmt::format("motion '{}'", text));
  if (!kv.count("a0") || !kv.count("f"))
    throw InputError(fmt::format("motion '{}': harmonic needs a0= and f=", text));
  const double a0 = parse_acceleration(kv["a0"]);
  if (!(a0 > 0.0))
    throw InputError(
        fmt::format("motion '{}': a0 must be a positive amplitude (use 'none' for no motion)", text));
  char* end = nullptr;
  const double f = std::strtod(kv["f"].c_str(), &end);
  // 100 Hz is above any earthquake or shake-table motion (records hold nothing above their 25-50 Hz filters).
  if (kv["f"].empty() || *end != '\0' || !(f > 0.0) || !(f <= 100.0))
    throw InputError(fmt::format("motion '{}': f must be a frequency in (0, 100] Hz", text));
  for (const auto& [k, v] : kv)
    if (k != "a0" && k != "f" && k != "cycles")
      throw InputError(fmt::format("motion '{}': unknown key '{}' (a0, f, cycles)", text, k));
  Excitation e = harmonic(a0, f);
  if (kv.count("cycles")) {
    const double n = std::strtod(kv["cycles"].c_str(), &end);
    if (kv["cycles"].empty() || *end != '\0' || !(n > 0.0) || !(n <= 1e6))
      throw InputError(fmt::format("motion '{}': cycles must be a positive number of cycles", text));
    e.cycles = n;
  }
  e.label = std::string(text);
  return e;
}

double Excitation::at(double t) const {
  switch (kind) {
    case Kind::None:
      return 0.0;
    case Kind::Harmonic:
      if (cycles > 0.0 && frequency * t >= cycles) return 0.0;  // a pulse of `cycles` cycles from rest
      return a0 * std::sin(2.0 * kPi * frequency * t);
    case Kind::Record:
      return record.at(record.t0 + t);
  }
  return 0.0;
}

double Excitation::peak(double t0, double t1) const {
  switch (kind) {
    case Kind::None:
      return 0.0;
    case Kind::Harmonic:
      return cycles > 0.0 && frequency * t0 >= cycles ? 0.0 : std::abs(a0);
    case Kind::Record: {
      double m = 0.0;
      for (std::size_t i = 0; i < record.size(); ++i) {
        const double t = record.time(i) - record.t0;
        if (t >= t0 && t <= t1) m = std::max(m, std::abs(record.values[i]));
      }
      return m;
    }
  }
  return 0.0;
}

std::string to_string(RunStatus s) { return s == RunStatus::Completed ? "completed" : "interrupted"; }

double SimulationConfig::smoothing_length() const { return coefh * std::sqrt(static_cast<double>(dim)) * dx; }

double SimulationConfig::sound_speed() const { return coefsound * std::sqrt(gravity * fill); }

int SimulationConfig::rate_evaluations_per_step() const { return integrator == "verlet" ? 1 : 2; }

double SimulationConfig::probe_distance() const {
  return probe_inset > 0.0 ? probe_inset : 2.0 * smoothing_length();
}

void SimulationConfig::validate() const {
  for (const auto& f : config_fields()) {
    check_field(f, *this);
    if (f.also) f.also(*this);
  }
}

namespace {

/// The excitation's details: kind, parameters, sample count, dt and a checksum of the samples.
nlohmann::json motion_detail(const Excitation& e) {
  double sum = 0.0;
  for (double v : e.record.values) sum += v;
  nlohmann::json j = {{"kind", e.kind == Excitation::Kind::None       ? "none"
                               : e.kind == Excitation::Kind::Harmonic ? "harmonic"
                                                                      : "record"},
                      {"a0_m_s2", e.a0},
                      {"frequency_hz", e.frequency},
                      {"samples", e.record.size()},
                      {"dt_s", e.record.dt},
                      {"t0_s", e.record.t0},
                      {"sum_m_s2", fmt::format("{:.17g}", sum)}};
  if (e.cycles > 0.0) j["cycles"] = e.cycles;  // only for a pulse: a continuous motion's hashes are unchanged
  return j;
}

template <class T>
void put(nlohmann::json& j, const std::string& key, const T& v) {
  if constexpr (std::is_same_v<T, std::filesystem::path>)
    j[key] = v.string();
  else if constexpr (std::is_same_v<T, Tank>)
    j[key] = v.spec();
  else if constexpr (std::is_same_v<T, Excitation>) {
    j[key] = v.label;
    j["motion_detail"] = motion_detail(v);
  } else
    j[key] = v;
}

}  // namespace

nlohmann::json SimulationConfig::to_json() const {
  nlohmann::json j;
  for (const auto& f : config_fields())
    std::visit([&](auto m) { put(j, std::string(f.json), this->*m); }, f.member);
  j["h_m"] = smoothing_length();
  j["c0_m_s"] = sound_speed();
  return j;
}

nlohmann::json SimulationConfig::result_json() const {
  nlohmann::json j = to_json();
  for (const auto& f : config_fields())
    if (f.affects == Affects::Nothing) j.erase(std::string(f.json));
  return j;
}

}  // namespace slosh::solver
