#pragma once
// Public API of slosh::solver: weakly-compressible SPH (WCSPH, SPHysics lineage, design docs/solver.md) for a
// rigid box or vertical cylinder under a horizontal ground acceleration, solved in the tank frame.
// Keep this header stable: the pipeline codes against it.
//
// Example:
//   slosh::solver::SimulationConfig cfg;
//   cfg.tank = slosh::Tank::parse("box:L=3,B=3,H=3");
//   cfg.fill = 2.0;
//   cfg.excitation = slosh::solver::Excitation::parse("harmonic:a0=0.02g,f=0.4");
//   cfg.out_dir = "out/box";
//   auto summary = slosh::solver::run_simulation(cfg);   // writes out/box/probes.csv, run.json, ...
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "slosh/common/tank.hpp"
#include "slosh/common/time_series.hpp"
#include "slosh/common/units.hpp"

namespace slosh::solver {

/// The horizontal ground acceleration a_g(t) along x (m/s^2), t measured from the start of the motion
/// (the solver evaluates at(t_sim + SimulationConfig::start)).
struct Excitation {
  enum class Kind { None, Harmonic, Record };
  Kind kind = Kind::None;
  double a0 = 0.0;         ///< harmonic amplitude, m/s^2 (a_g = a0 sin(2 pi f t), from rest)
  double frequency = 0.0;  ///< harmonic frequency, Hz
  double cycles = 0.0;     ///< harmonic: a pulse of this many cycles from t = 0, then none; 0 = continuous
  TimeSeries record;  ///< Record: acceleration in m/s^2, already scaled; a_g(t) = record.at(record.t0 + t)
  std::string label = "none";  ///< for run.json (file name, "harmonic:a0=..,f=..")

  static Excitation none();
  static Excitation harmonic(double a0_m_s2, double frequency_hz);
  /// `accel` in m/s^2 (TimeSeries.units is not converted: scale it before).
  static Excitation from_record(TimeSeries accel, std::string label);
  /// "none", "harmonic:a0=0.02g,f=0.4" or the pulse "harmonic:a0=0.02g,f=0.5,cycles=2" (a0 takes unit
  /// suffixes: g, m/s2, gal). Anything else throws InputError (records are read by the caller: solver/ knows
  /// no record formats).
  static Excitation parse(std::string_view text);

  /// a_g at motion time t (s), m/s^2 (0 outside a record).
  double at(double t) const;
  /// Peak |a_g| over motion times [t0, t1] (records: over the samples in it), m/s^2.
  double peak(double t0, double t1) const;
};

/// Every option of `slosh simulate`; defaults are the paper's (SPHysics) settings. Call validate(). Each
/// field has a row in its field table (config_fields.hpp; rows in solver/src/config_fields*.cpp: JSON key,
/// option, check, study use): add one with it.
struct SimulationConfig {
  // --- problem
  Tank tank;                  ///< default box:L=3,B=3,H=3
  double fill = 2.0;          ///< still-water depth D, m
  int dim = 3;                ///< 3, or 2 (the x-z slice of a box; forces and masses then per metre of width)
  Excitation excitation;      ///< default none
  double initial_tilt = 0.0;  ///< wall amplitude A (m) of an initial first-mode surface, released from rest

  // --- resolution and time
  double dx = 0.05;         ///< initial particle spacing, m
  double duration = 20.0;   ///< simulated time, s
  double start = 0.0;       ///< time offset into the motion, s (simulated t = 0 is motion time start)
  double output_dt = 0.01;  ///< probe interval, s
  double vtk_dt = 0.0;      ///< VTK particle snapshot interval, s (0 = off)
  std::vector<double> pressure_times;  ///< wall pressure profiles written at these times, s
  double pressure_series_dt = 0.1;     ///< low-rate wall pressure time series interval, s (0 = off)
  /// Distance of the wall elevation lines inside the inner surface, m; 0 = two smoothing lengths, 2h
  /// (docs/solver.md 3). With dynamic boundaries the liquid column next to a wall is nearly pinned, and a
  /// line at h reads the wall elevation 25-40 % low (measured, 2D L/dx = 30 and 60); 2h is clear of it. A
  /// second line lies h further in; the elevation at the wall is extrapolated from the two (probes.csv).
  double probe_inset = 0.0;

  // --- formulation (docs/solver.md section 1)
  std::string kernel =
      "cubic-spline";         ///< "cubic-spline" (Monaghan & Lattanzio 1985) | "wendland-c2" (Wendland 1995)
  double coefh = 0.92;        ///< h = coefh * sqrt(dim) * dx (SPHysics convention, 2D and 3D)
  double coefsound = 35.0;    ///< c0 = coefsound * sqrt(g D)
  double rho0 = 1000.0;       ///< reference density, kg/m^3
  double gamma = 7.0;         ///< Tait exponent
  double gravity = kGravity;  ///< m/s^2, along -z
  std::string viscosity =
      "artificial";    ///< "artificial" (Monaghan 1992, alpha) | "laminar" (Lo & Shao 2002, nu)
  double alpha = 0.1;  ///< artificial viscosity coefficient
  double nu = 1.0e-6;  ///< kinematic viscosity for "laminar", m^2/s
  /// Factor on the viscosity (alpha or nu) of liquid-wall pairs (DualSPHysics' ViscoBoundFactor); 1 = the
  /// paper's dynamic boundary, where the wall pairs carry the liquid's viscosity.
  double viscosity_wall_factor = 1.0;
  std::string viscosity_sound_speed = "local";  ///< "local" c = c0 (rho/rho0)^3 (SPHysics) | "constant" c0
  double delta = 0.0;  ///< density diffusion coefficient (delta-SPH, Molteni & Colagrossi 2009); 0 = off
  /// The diffused density difference: "molteni-colagrossi" (rho_a - rho_b, Molteni & Colagrossi 2009) |
  /// "fourtakas" (minus its hydrostatic part along the tank frame's body force, Fourtakas et al. 2019), which
  /// stops the diffusion from wearing down the hydrostatic density gradient of a liquid at rest.
  std::string density_diffusion = "molteni-colagrossi";
  int shepard_every = 30;  ///< Shepard density filter every N steps; 0 = off
  double xsph = 0.5;       ///< XSPH epsilon (Monaghan 1989); 0 = off
  std::string tensile =
      "auto";  ///< tensile correction (Monaghan 2000): "auto" (on with cubic-spline) | "on" | "off"
  std::string integrator =
      "predictor-corrector";  ///< "predictor-corrector" (Monaghan 1989) | "symplectic" | "verlet"
  std::string precision =
      "single";              ///< pair arithmetic: "single" (float, r_ab from double positions) | "double"
  double cfl = 0.2;          ///< Courant number of the variable time step
  double first_dt = 5.0e-5;  ///< first time step, s
  /// Wall model (docs/solver.md section 8): "dynamic" (Crespo et al. 2007, the paper's: boundary densities
  /// from the continuity equation, no-slip) | "adami" (Adami, Hu & Adams 2012: each boundary particle's
  /// pressure extrapolated from the liquid around it with the tank frame's body force g - a_g(t) x, so the
  /// wall pressure follows the liquid; free slip with viscosity_wall_factor 0).
  std::string boundary = "dynamic";
  int boundary_layers = 2;  ///< boundary particle layers; 1 .. ceil(2h/dx)
  /// Adami walls: the factor beta on the acoustic pressure beta rho0 c0 u_n that liquid closer to a wall
  /// particle than dx adds where it approaches the wall at u_n (weighted average; one-sided like the wall's
  /// P >= 0); 0 = off (docs/solver.md section 8, walls.cpp).
  double wall_impedance = 0.0;
  /// Adami walls: how much of the liquid's own pressure term P_a/rho_a^2 a boundary particle carries (its
  /// pairs' pressure term is psi_w P_a/rho_a^2 + P_w/rho_w^2): "full" (psi_w = 1, Adami et al. 2012 as
  /// published) | "liquid" (psi_w from the liquid in the wall particle's support against a full tank's:
  /// 0 where the wall stands above the liquid, whose mirror image is empty there; walls.cpp,
  /// docs/solver.md section 8).
  std::string wall_occupancy = "full";
  /// A named set of formulation settings (apply_formulation, config_fields.hpp): "paper" (the defaults) |
  /// "accurate" (docs/solver.md section 8). Each setting of the set that an option or study key gives
  /// explicitly overrides it; the set itself changes nothing a run computes.
  std::string formulation = "paper";
  /// Cylinder liquid placement (docs/solver.md 2): "rings" (concentric rings at (k + 1/2) dx, conforming to
  /// the ring walls) | "cartesian" (the paper's lattice, r <= R - dx/2). The Cartesian disc leaves gaps of 1
  /// to 2 dx against the smooth wall that drive a spurious circulation at rest (measured: 5 dx displacement,
  /// 19 mm surface error after 2 s at dx 0.05 m); the rings relax by 0.5 dx.
  std::string cylinder_liquid = "rings";
  /// Initial liquid arrangement: "lattice" (the paper's) | "relaxed" (moved to rest under its hydrostatic
  /// load before t = 0, docs/solver.md section 8; only a still surface: with an initial tilt the lattice).
  std::string packing = "lattice";
  /// With packing "relaxed": a file of the relaxed liquid state that runs of the same tank, fill, resolution
  /// and physics share (packing_key). Read when it holds this run's key; otherwise the run relaxes and
  /// writes it (atomically). "" = relax in the run. A run started from it equals one that relaxed itself.
  std::filesystem::path packing_state;

  // --- execution and output
  int threads = 0;  ///< 0 = all cores
  std::filesystem::path out_dir = "sph-out";
  bool resume = false;               ///< continue from out_dir/checkpoint.bin
  double checkpoint_minutes = 10.0;  ///< wall-clock interval between checkpoints (also one at the end)
  bool quiet = false;                ///< no progress output (the library itself never prints; the CLI does)
  bool track_displacement = false;   ///< keep initial positions; health.csv then reports the max displacement
  double max_memory_fraction = 0.8;  ///< refuse runs whose estimate exceeds this fraction of physical memory

  /// Throws InputError naming the field ("dx: must be positive ..."): each row's check of config_fields(), in
  /// the table's order.
  void validate() const;
  /// The smoothing length h, m.
  double smoothing_length() const;
  /// Reference sound speed c0 = coefsound sqrt(g D), m/s.
  double sound_speed() const;
  /// Rate evaluations per time step: 1 for the Verlet step, 2 for the predictor-corrector and symplectic.
  int rate_evaluations_per_step() const;
  /// Distance of the wall elevation lines inside the wall: probe_inset, or 2h when it is 0, m.
  double probe_distance() const;
  /// Every field by name, with units ("dx_m"), plus the derived h_m and c0_m_s and the excitation's details
  /// ("motion_detail": kind, parameters, sample count, dt and a checksum of the samples): run.json "config".
  nlohmann::json to_json() const;
  /// to_json() without the fields that cannot change a run's result (Affects::Nothing in the table: threads,
  /// out_dir, resume, checkpoint_minutes, quiet, max_memory_fraction): what hashes, simulation ids and
  /// checkpoints compare.
  nlohmann::json result_json() const;
};

struct ParticleCounts {
  std::size_t fluid = 0;
  std::size_t boundary = 0;
  std::size_t total() const { return fluid + boundary; }
};

/// Particle counts without running or allocating the particle arrays (validates the config).
ParticleCounts count_particles(const SimulationConfig& config);

struct MemoryEstimate {
  ParticleCounts particles;
  std::size_t bytes = 0;  ///< particle arrays + cell grid
  double bytes_per_particle = 0.0;
  std::size_t physical_bytes = 0;  ///< this machine's physical memory (sysconf), 0 if unknown
};
MemoryEstimate estimate(const SimulationConfig& config);

/// Reported to the progress callback after every time step.
struct Progress {
  double t = 0.0;           ///< simulated time, s
  double duration = 0.0;    ///< simulated time at the end, s
  std::uint64_t steps = 0;  ///< time steps taken (including those before a resume)
  double wall_s = 0.0;      ///< wall seconds of this process's run so far
  double step_dt = 0.0;     ///< length of the step just taken, s
  /// Forces of the liquid at the middle of that step (the rates that advanced it): on the roof, upward, and
  /// along x on the whole tank (base shear), N (N/m in 2D); probes.csv sums them into peaks and impulses.
  double roof_force_N = 0.0, base_shear_N = 0.0;
};
using ProgressFn = std::function<void(const Progress&)>;

/// Completed: reached `duration`. Interrupted: the cancel flag was set; a checkpoint was written and the run
/// can be continued with resume = true (no exception is thrown for an interruption), unless it was set while
/// the initial packing relaxed (RunSummary::while_relaxing): then the run had not started, nothing was
/// written, and it is run again from the start.
enum class RunStatus { Completed, Interrupted };
std::string to_string(RunStatus s);

struct RunSummary {
  RunStatus status = RunStatus::Completed;
  ParticleCounts particles;
  std::uint64_t steps = 0;  ///< total time steps (including those before a resume)
  double t_end = 0.0;       ///< simulated time reached, s
  double wall_s = 0.0;      ///< wall seconds of this process's run
  bool resumed = false;
  bool while_relaxing = false;  ///< interrupted before t = 0, while relaxing the initial packing
  // Peaks over the probes written by this run and any resumed part (from probes.csv).
  double eta_max_m = 0.0;         ///< max over both elevation lines of eta (run-up), m
  double eta_abs_max_m = 0.0;     ///< max |eta| over both elevation lines, m
  double eta_wall_max_m = 0.0;    ///< max over both walls of eta extrapolated to the wall, m
  double roof_force_max_N = 0.0;  ///< max upward roof force over every time step, N (N/m in 2D)
  double base_shear_abs_max_N = 0.0;
  double base_moment_abs_max_Nm = 0.0;
  double ke_max_J_per_kg = 0.0;
  double dt_min_s = 0.0;
  std::filesystem::path probes_csv, run_json, checkpoint, health_csv, pressure_series_csv, vtk_dir;
  std::vector<std::filesystem::path> pressure_profiles;
};

/// Runs (or resumes) a simulation and writes into config.out_dir:
///   probes.csv
///   t_s,ag_m_s2,eta_pos_m,eta_neg_m,ke_J_per_kg,roof_force_N,base_shear_N,base_moment_Nm,mass_kg,dt_s,
///   eta_pos_outer_m,eta_neg_outer_m,eta_wall_pos_m,eta_wall_neg_m,roof_force_peak_N,roof_impulse_Ns,
///   base_shear_peak_N,base_shear_impulse_Ns
///   health.csv, pressure_tT.TTT.csv, pressure_series.csv, vtk/*.vtp (+ particles.pvd), run.json,
///   checkpoint.bin
/// Throws InputError (bad config, not enough memory), IoError, NumericalError (instability: names the time,
/// particle and quantity; the last good checkpoint and the probes written so far are kept).
RunSummary run_simulation(const SimulationConfig& config, const ProgressFn& progress = {},
                          std::atomic<bool>* cancel = nullptr);

/// What a relaxed packing did (run.json "packing"; docs/solver.md section 8).
struct PackingSummary {
  bool converged = false;
  bool read = false;         ///< read from config.packing_state (no relaxation run)
  bool interrupted = false;  ///< the cancel flag stopped the relaxation: nothing was written
  int iterations = 0;        ///< rate evaluations of the relaxation
  double residual = 0.0;     ///< the largest liquid acceleration left, m/s^2
  double tolerance = 0.0;    ///< m/s^2
  double wall_s = 0.0;
};
/// The fields of `config` a relaxed packing depends on, as text: runs with the same key relax to the same
/// state (their motion, window, outputs and execution settings may differ).
std::string packing_key(const SimulationConfig& config);
/// Makes config.packing_state hold the relaxed state of `config` (packing "relaxed", no initial tilt, a
/// packing_state set): reads it when the file already holds this key, else relaxes and writes it. For a
/// study's cases that share one tank and fill. `cancel` is polled every relaxation iteration; once set, it
/// returns with `interrupted` and writes nothing.
PackingSummary prepare_packing(const SimulationConfig& config, const std::atomic<bool>* cancel = nullptr);

}  // namespace slosh::solver
