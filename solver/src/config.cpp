// SimulationConfig::validate and the Excitation value type.
#include <cmath>
#include <map>
#include <string>

#include "slosh/common/error.hpp"
#include "slosh/common/key_values.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/kernel.hpp"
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
    if (k != "a0" && k != "f")
      throw InputError(fmt::format("motion '{}': unknown key '{}' (a0, f)", text, k));
  Excitation e = harmonic(a0, f);
  e.label = std::string(text);
  return e;
}

double Excitation::at(double t) const {
  switch (kind) {
    case Kind::None:
      return 0.0;
    case Kind::Harmonic:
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
      return std::abs(a0);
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

double SimulationConfig::probe_distance() const {
  return probe_inset > 0.0 ? probe_inset : 2.0 * smoothing_length();
}

namespace {
void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw InputError(fmt::format("{}: {}", field, what));
}
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }
}  // namespace

void SimulationConfig::validate() const {
  tank.validate();
  require(std::isfinite(fill), "fill", "must be a number");
  try {
    tank.validate_fill(fill);
  } catch (const InputError& e) {
    throw InputError(fmt::format("fill: {}", e.what()));  // names the field, like every other check
  }
  require(dim == 2 || dim == 3, "dim", fmt::format("must be 2 or 3, got {}", dim));
  require(dim == 3 || tank.is_box(), "dim", "2D is the x-z slice of a box; a cylinder needs dim 3");
  require(finite_pos(dx), "dx", "must be a positive spacing in m");
  require(fill / dx >= 4.0, "dx",
          fmt::format("{} m is too coarse for fill {} m (need at least 4 layers)", dx, fill));
  require(tank.half_extent_x() * 2.0 / dx >= 8.0, "dx",
          "too coarse for the tank (need at least 8 particles across)");
  require(finite_pos(duration), "duration", "must be positive, s");
  require(std::isfinite(start) && start >= 0.0, "start", "must be >= 0 s");
  require(excitation.kind != Excitation::Kind::Record || start < excitation.record.duration(), "start",
          fmt::format("{} s is at or past the end of the motion, which is {} s long", start,
                      excitation.record.duration()));
  require(finite_pos(output_dt), "output_dt", "must be positive, s");
  require(std::isfinite(vtk_dt) && vtk_dt >= 0.0, "vtk_dt", "must be >= 0 s (0 = off)");
  require(std::isfinite(pressure_series_dt) && pressure_series_dt >= 0.0, "pressure_series_dt",
          "must be >= 0 s");
  for (double t : pressure_times)
    require(std::isfinite(t) && t >= 0.0 && t <= duration, "pressure_times",
            fmt::format("{} s is outside [0, duration = {} s]", t, duration));
  parse_kernel(kernel);
  require(finite_pos(coefh) && coefh >= 0.5 && coefh <= 3.0, "coefh", "must be in [0.5, 3]");
  // After coefh: the lines' distance is a multiple of h.
  require(std::isfinite(probe_inset) && probe_inset >= 0.0, "probe_inset", "must be >= 0 m (0 = 2h)");
  require(probe_distance() + smoothing_length() < tank.half_extent_x(), "probe_inset",
          fmt::format("the elevation lines at {} m and {} m inside the wall must lie inside the tank "
                      "(half length {} m)",
                      probe_distance(), probe_distance() + smoothing_length(), tank.half_extent_x()));
  require(finite_pos(coefsound), "coefsound", "must be positive");
  require(finite_pos(rho0), "rho0", "must be positive, kg/m^3");
  require(finite_pos(gamma), "gamma", "must be positive");
  require(finite_pos(gravity), "gravity", "must be positive, m/s^2");
  require(viscosity == "artificial" || viscosity == "laminar", "viscosity",
          "must be 'artificial' or 'laminar'");
  require(std::isfinite(alpha) && alpha >= 0.0, "alpha", "must be >= 0");
  require(std::isfinite(nu) && nu >= 0.0, "nu", "must be >= 0, m^2/s");
  require(std::isfinite(viscosity_wall_factor) && viscosity_wall_factor >= 0.0, "viscosity_wall_factor",
          "must be >= 0 (1 = the paper's)");
  require(viscosity_sound_speed == "local" || viscosity_sound_speed == "constant", "viscosity_sound_speed",
          "must be 'local' or 'constant'");
  require(std::isfinite(delta) && delta >= 0.0 && delta <= 1.0, "delta", "must be in [0, 1] (0 = off)");
  require(shepard_every >= 0, "shepard_every", "must be >= 0 (0 = off)");
  require(std::isfinite(xsph) && xsph >= 0.0 && xsph <= 1.0, "xsph", "must be in [0, 1]");
  require(tensile == "auto" || tensile == "on" || tensile == "off", "tensile", "must be auto, on or off");
  require(integrator == "predictor-corrector" || integrator == "symplectic", "integrator",
          "must be 'predictor-corrector' or 'symplectic'");
  require(cylinder_liquid == "rings" || cylinder_liquid == "cartesian", "cylinder_liquid",
          "must be 'rings' or 'cartesian'");
  require(precision == "single" || precision == "double", "precision", "must be 'single' or 'double'");
  require(finite_pos(cfl) && cfl <= 1.0, "cfl", "must be in (0, 1]");
  require(finite_pos(first_dt), "first_dt", "must be positive, s");
  const int max_layers = static_cast<int>(std::ceil(2.0 * smoothing_length() / dx - 1e-9));
  require(boundary_layers >= 1 && boundary_layers <= max_layers, "boundary_layers",
          fmt::format("must be in [1, ceil(2h/dx) = {}]", max_layers));
  require(std::isfinite(initial_tilt) && std::abs(initial_tilt) < 0.5 * fill &&
              std::abs(initial_tilt) < tank.height - fill,
          "initial_tilt", "must be smaller than half the fill and than the freeboard");
  require(threads >= 0, "threads", "must be >= 0 (0 = all cores)");
  require(std::isfinite(checkpoint_minutes) && checkpoint_minutes >= 0.0, "checkpoint_minutes",
          "must be >= 0");
  require(max_memory_fraction > 0.0 && max_memory_fraction <= 1.0, "max_memory_fraction",
          "must be in (0, 1]");
  require(!out_dir.empty(), "out_dir", "must not be empty");
}

nlohmann::json SimulationConfig::to_json() const {
  nlohmann::json j;
  j["tank"] = tank.spec();
  j["fill_m"] = fill;
  j["dim"] = dim;
  j["motion"] = excitation.label;
  double sum = 0.0;
  for (double v : excitation.record.values) sum += v;
  j["motion_detail"] = {{"kind", excitation.kind == Excitation::Kind::None       ? "none"
                                 : excitation.kind == Excitation::Kind::Harmonic ? "harmonic"
                                                                                 : "record"},
                        {"a0_m_s2", excitation.a0},
                        {"frequency_hz", excitation.frequency},
                        {"samples", excitation.record.size()},
                        {"dt_s", excitation.record.dt},
                        {"t0_s", excitation.record.t0},
                        {"sum_m_s2", fmt::format("{:.17g}", sum)}};
  j["initial_tilt_m"] = initial_tilt;
  j["dx_m"] = dx;
  j["duration_s"] = duration;
  j["start_s"] = start;
  j["output_dt_s"] = output_dt;
  j["vtk_dt_s"] = vtk_dt;
  j["pressure_times_s"] = pressure_times;
  j["pressure_series_dt_s"] = pressure_series_dt;
  j["probe_inset_m"] = probe_inset;
  j["kernel"] = kernel;
  j["coefh"] = coefh;
  j["h_m"] = smoothing_length();
  j["coefsound"] = coefsound;
  j["c0_m_s"] = sound_speed();
  j["rho0_kg_m3"] = rho0;
  j["gamma"] = gamma;
  j["gravity_m_s2"] = gravity;
  j["viscosity"] = viscosity;
  j["alpha"] = alpha;
  j["nu_m2_s"] = nu;
  j["viscosity_wall_factor"] = viscosity_wall_factor;
  j["viscosity_sound_speed"] = viscosity_sound_speed;
  j["delta"] = delta;
  j["shepard_every"] = shepard_every;
  j["xsph"] = xsph;
  j["tensile"] = tensile;
  j["integrator"] = integrator;
  j["precision"] = precision;
  j["cfl"] = cfl;
  j["first_dt_s"] = first_dt;
  j["boundary_layers"] = boundary_layers;
  j["cylinder_liquid"] = cylinder_liquid;
  j["threads"] = threads;
  j["out_dir"] = out_dir.string();
  j["resume"] = resume;
  j["checkpoint_minutes"] = checkpoint_minutes;
  j["quiet"] = quiet;
  j["track_displacement"] = track_displacement;
  j["max_memory_fraction"] = max_memory_fraction;
  return j;
}

nlohmann::json SimulationConfig::result_json() const {
  nlohmann::json j = to_json();
  for (const char* k : {"threads", "out_dir", "resume", "checkpoint_minutes", "quiet", "max_memory_fraction"})
    j.erase(k);
  return j;
}

}  // namespace slosh::solver
