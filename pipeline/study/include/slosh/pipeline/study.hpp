#pragma once
// The study file (TOML): tanks, fills, motions, processing, analytic and solver settings, presets.
// Plain structs with defaults; parse_study() reads a file, applies a preset and command-line overrides
// (`--set solver.dx=0.1`), then validate(). Unknown keys and bad values throw InputError naming the file,
// line and key ("paper.toml:12: unknown key 'dxx' in [solver]").
//
// Example file (data/studies/paper.toml is the full one):
//   [study]
//   name = "demo"
//   [[tank]]
//   name = "rect"
//   spec = "box:L=3,B=3,H=3"
//   [fills]
//   cases = [2.0]
//   [[motion]]
//   name = "kobe"
//   file = "kobe_1995_KJMA_000.AT2"
//   fallback = { synth = { magnitude = 6.9, distance_km = 10, seed = 1995 } }
//   [solver]
//   dx = 0.15
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slosh/common/tank.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::pipeline {

/// Stochastic point-source recipe (Boore 2003; docs/spectra.md "Synthetic motions").
struct SynthRecipe {
  double magnitude = 6.0;        ///< moment magnitude M
  double distance_km = 10.0;     ///< hypocentral distance R, km
  double stress_drop_bar = 100;  ///< delta sigma, bar
  double kappa_s = 0.04;         ///< kappa0, s
  std::uint64_t seed = 1;        ///< random seed (deterministic output)
  double dt = 0.01;              ///< sample interval, s
  double duration = 0.0;         ///< record length, s (0 = the method's: a window covering 2 Td plus a tail)
  void validate(const std::string& where) const;
  nlohmann::json to_json() const;
  /// "synthetic (Boore 2003): M 6.9, R 10 km, stress drop 100 bar, kappa0 0.04 s, seed 1995".
  std::string describe() const;
};

struct MotionSpec {
  std::string name;   ///< file-name safe id ("kobe")
  std::string label;  ///< for tables and plots ("Kobe 1995")
  std::string file;   ///< record file name (looked up beside the study file, then in each records dir)
  std::string units;  ///< units for files without a units header ("m/s2"), empty = from the file
  std::optional<SynthRecipe> synth;     ///< the motion is synthetic
  std::optional<SynthRecipe> fallback;  ///< used (loudly) when `file` is not found
  std::string note;                     ///< free text for the report
  std::size_t line = 0;                 ///< line in the study file (for errors)
};

struct TankSpec {
  std::string name;   ///< "rect"
  std::string label;  ///< "rectangular"
  Tank tank;
  std::string spec;      ///< the spec string as given
  std::size_t line = 0;  ///< line in the study file (for errors)
};

struct ProcessingSettings {
  std::string scale_pga = "0.6g";   ///< target PGA (units suffix allowed); "none" to keep the record's
  std::string baseline = "linear";  ///< none | mean | linear
  double filter_low_hz = 0.0;       ///< Butterworth high-pass corner, Hz (0 = off)
  double filter_high_hz = 0.0;      ///< Butterworth low-pass corner, Hz (0 = off)
  int filter_order = 4;
  double spectrum_damping = 0.005;               ///< fraction of critical (paper: 0.5 %)
  std::string spectrum_periods = "0.02:10:150";  ///< spectra parse_periods() syntax
};

struct AnalyticSettings {
  int modes = 8;           ///< excited convective modes in the Veletsos series
  double damping = 0.005;  ///< modal damping, fraction of critical (water, EN 1998-4)
};

/// The study's default solver configuration: SimulationConfig's defaults with the study defaults of its
/// field table (solver/config_fields.hpp) where they differ (pipeline/study/src/settings.cpp).
solver::SimulationConfig study_solver_defaults();

/// SPH settings: the study keys solver.NAME of SimulationConfig's fields (StudyUse::Key in its field table),
/// plus the keys only a study has (the window, the probe lines, the pressure times, the case scheduling).
struct SolverSettings {
  /// Every solver.NAME key of the field table lands here; base_config() adds the case (tank, fill, motion).
  solver::SimulationConfig config = study_solver_defaults();
  double window = 0.0;                ///< simulated duration, s (0 = the whole processed record)
  std::string window_start = "auto";  ///< "auto" (1 s before 5 % Arias intensity) or seconds into the record
  /// Wall elevation lines this many smoothing lengths inside the walls (docs/solver.md 3: 2h, clear of the
  /// layer that dynamic boundary particles pin; a second line lies h further in, for the wall extrapolation).
  double probe_inset_h = 2.0;
  std::vector<double> pressure_times{2.3, 2.7, 3.0};  ///< s from the window start (paper Figs. 15, 16)
  int concurrent_cases = 1;  ///< SPH cases at once (each gets threads / concurrent_cases threads)
};

struct PeriodSettings {
  bool sph_free_decay = false;  ///< also measure SPH free-decay periods (one SPH run per tank x fill)
  bool damping_check = true;    ///< one free-decay run (first tank, first case fill) with the case settings:
                                ///< its log-decrement damping is reported beside the preset
  double free_decay_amplitude = 0.05;  ///< initial first-mode wall amplitude, m
  double free_decay_duration = 10.0;   ///< s
};

struct OutputSettings {
  bool plots = true;
};

struct Study {
  std::filesystem::path file;  ///< the study file ("" for a built-in)
  std::string name = "study";
  std::string title;
  std::string description;
  std::vector<TankSpec> tanks;
  std::vector<double> case_fills;    ///< m
  std::vector<double> period_fills;  ///< m (Table 2)
  std::vector<MotionSpec> motions;
  ProcessingSettings processing;
  AnalyticSettings analytic;
  SolverSettings solver;
  PeriodSettings periods;
  OutputSettings outputs;
  std::string preset = "quick";  ///< the preset applied
  /// What the preset, the file's [presets.NAME] and --set changed, in order: "solver.dx = 0.2 (preset
  /// quick; was 0.05, paper.toml:67)", and the preset values a study file's own value kept out.
  std::vector<std::string> applied;
  nlohmann::json preset_notes = nlohmann::json::object();  ///< [presets.NAME] notes = "..." per preset
  /// Where each setting that is not a default came from: "paper.toml:67", "preset quick", "--set".
  std::map<std::string, std::string> origins;

  /// "paper.toml:67: solver.dx" (or "--set: solver.dx", "paper.toml: solver.dx (default)"): how an error
  /// about `key` starts.
  std::string at_key(const std::string& key) const;
  /// Throws InputError naming the file, line and key.
  void validate() const;
  /// The scalar settings alone (part of validate()).
  void validate_settings() const;
  /// All settings as JSON (the canonical inputs recorded in the manifest and the report).
  nlohmann::json settings_json() const;
  const TankSpec& tank(const std::string& name) const;
  const MotionSpec& motion(const std::string& name) const;
};

/// Fill label in percent of the tank height ("67" for 2.00 m of 3 m).
std::string fill_percent(const Tank& tank, double fill);

/// A built-in preset: the overrides it applies and what it is for.
struct Preset {
  std::string name;
  std::string summary;
  std::vector<std::pair<std::string, std::string>> settings;  ///< key, TOML value
};
/// quick, quick-paper, paper, smoke, paper-accurate (see presets.cpp for the measured numbers behind
/// them).
std::vector<Preset> builtin_presets();

/// The preset applied when none is given.
inline constexpr const char* kDefaultPreset = "quick";

struct StudyOptions {
  /// Given (--preset on the command line): the preset's values override the study file's. Not given: the
  /// default preset fills in only what the study file leaves unset (a value written in the file wins).
  std::optional<std::string> preset{};
  std::vector<std::string> overrides{};  ///< "solver.dx=0.1", "motion.kobe.file=x.AT2", applied last
};

/// Reads and validates a study file.
Study parse_study(const std::filesystem::path& file, const StudyOptions& options = {});
/// Same from text (`file` names it in messages).
Study parse_study_text(const std::string& text, const std::filesystem::path& file,
                       const StudyOptions& options = {});

/// Applies one "key=value" override (value in TOML syntax; bare words are strings). Throws InputError.
void apply_override(Study& study, const std::string& assignment, const std::string& origin);

/// Every settable key with its current value (for --help and the report).
std::vector<std::pair<std::string, std::string>> list_settings(const Study& study);

}  // namespace slosh::pipeline
