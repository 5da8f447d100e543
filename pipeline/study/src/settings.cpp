// The registry of scalar study settings: one line per key, typed conversion from TOML with named errors.
#include "settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "slosh/common/error.hpp"
#include "slosh/solver/config_fields.hpp"

namespace slosh::pipeline::detail {

std::string at(const std::filesystem::path& file, const toml::source_region& src) {
  const std::string name = file.filename().string().empty() ? file.string() : file.filename().string();
  if (src.begin.line == 0) return name;
  return fmt::format("{}:{}", name, src.begin.line);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    default:
      return "a date or time";
  }
}

double as_double(const toml::node& n, const std::string& where) {
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  if (auto v = n.as_floating_point()) {
    if (!std::isfinite(v->get())) throw InputError(where + ": must be a finite number");
    return v->get();
  }
  throw InputError(fmt::format("{}: expected a number, got {}", where, type_name(n)));
}

long long as_int(const toml::node& n, const std::string& where) {
  if (auto v = n.as_integer()) return v->get();
  throw InputError(where + ": expected an integer");
}

bool as_bool(const toml::node& n, const std::string& where) {
  if (auto v = n.as_boolean()) return v->get();
  throw InputError(where + ": expected true or false");
}

std::string as_string(const toml::node& n, const std::string& where) {
  if (auto v = n.as_string()) return v->get();
  throw InputError(where + ": expected a string (in double quotes)");
}

std::vector<double> as_doubles(const toml::node& n, const std::string& where) {
  const auto* arr = n.as_array();
  if (!arr) {
    if (n.is_number()) return {as_double(n, where)};
    throw InputError(where + ": expected an array of numbers, e.g. [2.0, 2.85]");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < arr->size(); ++i)
    out.push_back(as_double(*arr->get(i), fmt::format("{}[{}]", where, i)));
  return out;
}

namespace {

template <class T>
T convert(const toml::node& n, const std::string& where) {
  if constexpr (std::is_same_v<T, double>)
    return as_double(n, where);
  else if constexpr (std::is_same_v<T, int>)
    return static_cast<int>(as_int(n, where));
  else if constexpr (std::is_same_v<T, bool>)
    return as_bool(n, where);
  else if constexpr (std::is_same_v<T, std::vector<double>>)
    return as_doubles(n, where);
  else if constexpr (std::is_same_v<T, std::string>) {
    // Numbers are accepted where a string may hold one ("0.6g" or 5.886; "auto" or 3.5).
    if (n.is_number()) return fmt::format("{}", as_double(n, where));
    return as_string(n, where);
  }
}

template <class T>
std::string show(const T& v) {
  if constexpr (std::is_same_v<T, std::string>)
    return fmt::format("\"{}\"", v);
  else if constexpr (std::is_same_v<T, std::vector<double>>)
    return fmt::format("[{}]", fmt::join(v, ", "));
  else
    return fmt::format("{}", v);
}

template <class Sec, class T>
Field field(std::string key, Sec Study::*sec, T Sec::*mem) {
  return Field{
      std::move(key),
      [sec, mem](Study& s, const toml::node& n, const std::string& w) { (s.*sec).*mem = convert<T>(n, w); },
      [sec, mem](const Study& s) { return show((s.*sec).*mem); }};
}

template <class T>
Field top(std::string key, T Study::*mem) {
  return Field{std::move(key),
               [mem](Study& s, const toml::node& n, const std::string& w) { s.*mem = convert<T>(n, w); },
               [mem](const Study& s) { return show(s.*mem); }};
}

template <class T>
constexpr bool kStudyType = std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, bool> ||
                            std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<double>>;

/// Calls fn(member) for a field whose type a study key can hold; throws std::logic_error for the others.
template <class Fn>
auto with_study_member(const solver::ConfigField& f, Fn fn) {
  return std::visit(
      [&](auto mem) {
        using T = std::remove_reference_t<decltype(std::declval<solver::SimulationConfig&>().*mem)>;
        if constexpr (kStudyType<T>)
          return fn(mem);
        else
          throw std::logic_error(fmt::format("solver field '{}': a study key cannot hold its type", f.name));
        return decltype(fn(&solver::SimulationConfig::dx))();
      },
      f.member);
}

void set_config(solver::SimulationConfig& c, const solver::ConfigField& f, const toml::node& n,
                const std::string& where) {
  with_study_member(f, [&](auto mem) {
    using T = std::remove_reference_t<decltype(c.*mem)>;
    c.*mem = convert<T>(n, where);
    return 0;
  });
}

/// The study key solver.NAME of SimulationConfig's field NAME, set in Study::solver.config.
Field config_key(const solver::ConfigField& f) {
  const solver::ConfigField* row = &f;  // a row of the immutable table: lives as long as the program
  with_study_member(f, [](auto) { return 0; });
  return Field{
      "solver." + std::string(f.name),
      [row](Study& s, const toml::node& n, const std::string& w) { set_config(s.solver.config, *row, n, w); },
      [row](const Study& s) {
        return with_study_member(*row, [&](auto mem) { return show(s.solver.config.*mem); });
      }};
}

// The report lists the solver keys in this order, kept so that reports compare across versions. The
// study's own keys are defined here; the others come from SimulationConfig's field table (StudyUse::Key),
// and a table key not named here follows the named ones in table order.
constexpr std::string_view kSolverKeyOrder =
    " dim dx window window_start kernel coefh coefsound alpha viscosity_wall_factor delta shepard_every xsph "
    "integrator cfl boundary_layers cylinder_liquid probe_inset_h output_dt vtk_dt pressure_times "
    "checkpoint_minutes concurrent_cases ";

std::vector<Field> solver_fields() {
  using SS = SolverSettings;
  std::vector<Field> keys = {
      field("solver.window", &Study::solver, &SS::window),
      field("solver.window_start", &Study::solver, &SS::window_start),
      field("solver.probe_inset_h", &Study::solver, &SS::probe_inset_h),
      field("solver.pressure_times", &Study::solver, &SS::pressure_times),
      field("solver.concurrent_cases", &Study::solver, &SS::concurrent_cases),
  };
  for (const auto& f : solver::config_fields())
    if (f.study == solver::StudyUse::Key) keys.push_back(config_key(f));
  const auto rank = [](const Field& f) {
    return kSolverKeyOrder.find(" " + f.key.substr(7) + " ");  // npos (last) when not named
  };
  std::stable_sort(keys.begin(), keys.end(),
                   [&](const Field& a, const Field& b) { return rank(a) < rank(b); });
  return keys;
}

std::vector<Field> make_fields() {
  using S = Study;
  std::vector<Field> v = {
      top("study.name", &S::name),
      top("study.title", &S::title),
      top("study.description", &S::description),
      top("fills.cases", &S::case_fills),
      top("fills.periods", &S::period_fills),
      field("processing.scale_pga", &S::processing, &ProcessingSettings::scale_pga),
      field("processing.baseline", &S::processing, &ProcessingSettings::baseline),
      field("processing.filter_low_hz", &S::processing, &ProcessingSettings::filter_low_hz),
      field("processing.filter_high_hz", &S::processing, &ProcessingSettings::filter_high_hz),
      field("processing.filter_order", &S::processing, &ProcessingSettings::filter_order),
      field("processing.spectrum_damping", &S::processing, &ProcessingSettings::spectrum_damping),
      field("processing.spectrum_periods", &S::processing, &ProcessingSettings::spectrum_periods),
      field("analytic.modes", &S::analytic, &AnalyticSettings::modes),
      field("analytic.damping", &S::analytic, &AnalyticSettings::damping),
  };
  for (auto& f : solver_fields()) v.push_back(std::move(f));
  for (auto& f : std::vector<Field>{
           field("periods.sph_free_decay", &S::periods, &PeriodSettings::sph_free_decay),
           field("periods.damping_check", &S::periods, &PeriodSettings::damping_check),
           field("periods.free_decay_amplitude", &S::periods, &PeriodSettings::free_decay_amplitude),
           field("periods.free_decay_duration", &S::periods, &PeriodSettings::free_decay_duration),
           field("outputs.plots", &S::outputs, &OutputSettings::plots),
       })
    v.push_back(std::move(f));
  return v;
}

}  // namespace

const std::vector<Field>& fields() {
  static const std::vector<Field> all = make_fields();  // immutable after first use
  return all;
}

const Field* find_field(const std::string& key) {
  for (const auto& f : fields())
    if (f.key == key) return &f;
  return nullptr;
}

}  // namespace slosh::pipeline::detail

namespace slosh::pipeline {

solver::SimulationConfig study_solver_defaults() {
  solver::SimulationConfig c;
  for (const auto& f : solver::config_fields())
    if (!f.study_default.empty()) {
      const auto doc = toml::parse("v = " + std::string(f.study_default));
      detail::set_config(c, f, *doc.get("v"), fmt::format("study default of solver.{}", f.name));
    }
  return c;
}

}  // namespace slosh::pipeline

namespace slosh::pipeline::detail {

void set_synth_field(SynthRecipe& r, const std::string& key, const toml::node& n, const std::string& where) {
  const std::string w = where + "." + key;
  if (key == "magnitude")
    r.magnitude = as_double(n, w);
  else if (key == "distance_km")
    r.distance_km = as_double(n, w);
  else if (key == "stress_drop_bar")
    r.stress_drop_bar = as_double(n, w);
  else if (key == "kappa_s")
    r.kappa_s = as_double(n, w);
  else if (key == "dt")
    r.dt = as_double(n, w);
  else if (key == "duration")
    r.duration = as_double(n, w);
  else if (key == "seed") {
    const long long s = as_int(n, w);
    if (s < 0) throw InputError(w + ": must be >= 0");
    r.seed = static_cast<std::uint64_t>(s);
  } else {
    throw InputError(
        fmt::format("{}: unknown key '{}' in synth (magnitude, distance_km, stress_drop_bar, kappa_s, "
                    "seed, dt, duration)",
                    where, key));
  }
}

}  // namespace slosh::pipeline::detail
