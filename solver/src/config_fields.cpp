// The field table of SimulationConfig (config_fields.hpp): one row per field, in the order validate()
// checks them. Messages are part of the interface: tests and docs/reliability.md quote them.
#include "slosh/solver/config_fields.hpp"

#include <cmath>

#include <fmt/format.h>

#include "config_table.hpp"
#include "slosh/common/error.hpp"

namespace slosh::solver {

FieldCheck positive(std::string_view m) {
  return {.kind = FieldCheck::Kind::Range, .lo = 0.0, .lo_open = true, .message = m};
}
FieldCheck at_least(double lo, std::string_view m) {
  return {.kind = FieldCheck::Kind::Range, .lo = lo, .message = m};
}
FieldCheck in_range(double lo, double hi, std::string_view m) {
  return {.kind = FieldCheck::Kind::Range, .lo = lo, .hi = hi, .message = m};
}
FieldCheck above_up_to(double lo, double hi, std::string_view m) {
  return {.kind = FieldCheck::Kind::Range, .lo = lo, .hi = hi, .lo_open = true, .message = m};
}
FieldCheck finite(std::string_view m) { return {.kind = FieldCheck::Kind::Range, .message = m}; }
FieldCheck one_of(std::vector<std::string_view> names, std::string_view m) {
  return {.kind = FieldCheck::Kind::Choice, .choices = std::move(names), .message = m};
}

std::string ConfigField::option() const {
  if (!cli.empty()) return std::string(cli);
  std::string o = "--" + std::string(name);
  for (char& ch : o)
    if (ch == '_') ch = '-';
  return o;
}

namespace {

using C = SimulationConfig;
using detail::kStudyRunsDefault;
using detail::require;

std::vector<ConfigField> problem_fields() {
  return {
      {.name = "tank",
       .member = &C::tank,
       .json = "tank",
       .help = "tank spec: box:L=..,B=..,H=.. or cylinder:R=..,H=..",
       .also = [](const C& c) { c.tank.validate(); },
       .study = StudyUse::PerCase,
       .study_note = "each [[tank]] spec"},
      {.name = "fill",
       .member = &C::fill,
       .json = "fill_m",
       .help = "still-water depth D, m",
       .check = finite("must be a number"),
       .also =
           [](const C& c) {
             try {
               c.tank.validate_fill(c.fill);
             } catch (const InputError& e) {
               throw InputError(fmt::format("fill: {}", e.what()));  // names the field, like every check
             }
           },
       .study = StudyUse::PerCase,
       .study_note = "fills.cases (free-decay runs: fills.periods or the first case fill)"},
      {.name = "excitation",
       .member = &C::excitation,
       .json = "motion",
       .help = "record file (any format spectra reads), 'none', or harmonic:a0=0.02g,f=0.4",
       .study = StudyUse::PerCase,
       .study_note = "each [[motion]] after processing (none for free-decay runs)",
       .cli = "--motion"},
  };
}

std::vector<ConfigField> resolution_fields() {
  return {
      {.name = "dim",
       .member = &C::dim,
       .json = "dim",
       .help = "3, or 2 (x-z slice of a box)",
       .check = in_range(2, 3, "must be 2 or 3, got {}"),
       .also =
           [](const C& c) {
             require(c.dim == 3 || c.tank.is_box(), "dim",
                     "2D is the x-z slice of a box; a cylinder needs dim 3");
           }},
      {.name = "dx",
       .member = &C::dx,
       .json = "dx_m",
       .help = "particle spacing, m",
       .check = positive("must be a positive spacing in m"),
       .also =
           [](const C& c) {
             require(c.fill / c.dx >= 4.0, "dx",
                     fmt::format("{} m is too coarse for fill {} m (need at least 4 layers)", c.dx, c.fill));
             require(c.tank.half_extent_x() * 2.0 / c.dx >= 8.0, "dx",
                     "too coarse for the tank (need at least 8 particles across)");
           }},
      {.name = "duration",
       .member = &C::duration,
       .json = "duration_s",
       .help = "simulated time, s",
       .check = positive("must be positive, s"),
       .affects = Affects::ResumableResult,
       .study = StudyUse::PerCase,
       .study_note = "solver.window (within the record); free-decay runs: periods.free_decay_duration"},
      {.name = "start",
       .member = &C::start,
       .json = "start_s",
       .help = "time offset into the motion, s",
       .check = at_least(0, "must be >= 0 s"),
       .also =
           [](const C& c) {
             const auto& e = c.excitation;
             require(e.kind != Excitation::Kind::Record || c.start < e.record.duration(), "start",
                     fmt::format("{} s is at or past the end of the motion, which is {} s long", c.start,
                                 e.record.duration()));
           },
       .study = StudyUse::PerCase,
       .study_note = "solver.window_start"},
  };
}

std::vector<ConfigField> output_fields() {
  return {
      {.name = "output_dt",
       .member = &C::output_dt,
       .json = "output_dt_s",
       .help = "probe interval, s",
       .check = positive("must be positive, s")},
      {.name = "vtk_dt",
       .member = &C::vtk_dt,
       .json = "vtk_dt_s",
       .help = "VTK snapshot interval, s (0 = off)",
       .check = at_least(0, "must be >= 0 s (0 = off)"),
       .affects = Affects::ResumableResult},
      {.name = "pressure_series_dt",
       .member = &C::pressure_series_dt,
       .json = "pressure_series_dt_s",
       .help = "wall pressure time series interval, s (0 = off)",
       .check = at_least(0, "must be >= 0 s"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "pressure_times",
       .member = &C::pressure_times,
       .json = "pressure_times_s",
       .help = "times of wall pressure profiles, s: 2.3,2.7,3.0",
       .also =
           [](const C& c) {
             for (double t : c.pressure_times)
               require(std::isfinite(t) && t >= 0.0 && t <= c.duration, "pressure_times",
                       fmt::format("{} s is outside [0, duration = {} s]", t, c.duration));
           },
       .affects = Affects::ResumableResult,
       .study = StudyUse::PerCase,
       .study_note = "solver.pressure_times (s from the window start, the paper's 2.3, 2.7, 3.0 s by "
                     "default), those inside the case's window"},
  };
}

}  // namespace

const std::vector<ConfigField>& config_fields() {
  static const std::vector<ConfigField> all = [] {  // immutable after first use
    std::vector<ConfigField> v = problem_fields();
    for (auto part :
         {resolution_fields(), output_fields(), detail::formulation_fields(), detail::execution_fields()})
      v.insert(v.end(), part.begin(), part.end());
    return v;
  }();
  return all;
}

const ConfigField* find_config_field(std::string_view name) {
  for (const auto& f : config_fields())
    if (f.name == name) return &f;
  return nullptr;
}

namespace {
template <class T>
void check_value(const ConfigField& f, const T& v) {
  const FieldCheck& k = f.check;
  bool ok = true;
  if constexpr (std::is_arithmetic_v<T>) {
    if (k.kind == FieldCheck::Kind::Range) {
      const auto x = static_cast<double>(v);
      ok = std::isfinite(x) && (k.lo_open ? x > k.lo : x >= k.lo) && (k.hi_open ? x < k.hi : x <= k.hi);
    }
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (k.kind == FieldCheck::Kind::Choice) {
      ok = false;
      for (auto n : k.choices) ok = ok || v == n;
    }
  }
  if (!ok) {
    std::string what;
    if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>)
      what = fmt::format(fmt::runtime(k.message), v);
    throw InputError(fmt::format("{}: {}", f.name, what));
  }
}
}  // namespace

void check_field(const ConfigField& f, const SimulationConfig& c) {
  if (f.check.kind == FieldCheck::Kind::None) return;
  std::visit([&](auto m) { check_value(f, c.*m); }, f.member);
}

}  // namespace slosh::solver
