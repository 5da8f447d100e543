// The rows of the formulation (docs/solver.md section 1) and execution fields of SimulationConfig's table
// (config_fields.hpp), in the order validate() checks them.
#include <cmath>

#include <fmt/format.h>

#include "config_table.hpp"
#include "slosh/solver/kernel.hpp"

namespace slosh::solver::detail {

namespace {

using C = SimulationConfig;

std::vector<ConfigField> kernel_and_state_fields() {
  return {
      {.name = "formulation",
       .member = &C::formulation,
       .json = "formulation",
       .help =
           "a named set of the settings below: paper (the SPHysics defaults) | accurate (Adami walls with "
           "free slip, Fourtakas delta-SPH, Wendland C2 at h = 1.59 dx, c0 = 15 sqrt(gD): docs/solver.md "
           "section 8); an option given explicitly overrides its setting",
       .check = one_of({"paper", "accurate"}, "must be 'paper' or 'accurate'"),
       // The set only chooses the other fields' values, which are hashed themselves.
       .affects = Affects::Nothing},
      {.name = "kernel",
       .member = &C::kernel,
       .json = "kernel",
       .help = "cubic-spline | wendland-c2",
       .also = [](const C& c) { parse_kernel(c.kernel); }},
      {.name = "coefh",
       .member = &C::coefh,
       .json = "coefh",
       .help = "h = coefh sqrt(dim) dx",
       .check = in_range(0.5, 3.0, "must be in [0.5, 3]")},
      // After coefh: the lines' distance is a multiple of h.
      {.name = "probe_inset",
       .member = &C::probe_inset,
       .json = "probe_inset_m",
       .help = "wall elevation lines this far inside the walls, m (0 = two smoothing lengths, 2h); a second "
               "line lies h further in, and probes.csv extrapolates both to the wall",
       .check = at_least(0, "must be >= 0 m (0 = 2h)"),
       .also =
           [](const C& c) {
             const double d = c.probe_distance(), h = c.smoothing_length(), half = c.tank.half_extent_x();
             require(d + h < half, "probe_inset",
                     fmt::format("the elevation lines at {} m and {} m inside the wall must lie inside the "
                                 "tank (half length {} m)",
                                 d, d + h, half));
           },
       .study = StudyUse::PerCase,
       .study_note = "solver.probe_inset_h smoothing lengths"},
      {.name = "coefsound",
       .member = &C::coefsound,
       .json = "coefsound",
       .help = "c0 = coefsound sqrt(g D)",
       .check = positive("must be positive")},
      {.name = "rho0",
       .member = &C::rho0,
       .json = "rho0_kg_m3",
       .help = "reference density, kg/m^3",
       .check = positive("must be positive, kg/m^3"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "gamma",
       .member = &C::gamma,
       .json = "gamma",
       .help = "Tait exponent",
       .check = positive("must be positive"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "gravity",
       .member = &C::gravity,
       .json = "gravity_m_s2",
       .help = "gravity, m/s^2, along -z",
       .check = positive("must be positive, m/s^2"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
  };
}

std::vector<ConfigField> viscosity_fields() {
  return {
      {.name = "viscosity",
       .member = &C::viscosity,
       .json = "viscosity",
       .help = "artificial (Monaghan 1992, --alpha) | laminar (Lo & Shao 2002, --nu)",
       .check = one_of({"artificial", "laminar"}, "must be 'artificial' or 'laminar'"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "alpha",
       .member = &C::alpha,
       .json = "alpha",
       .help = "artificial viscosity coefficient",
       .check = at_least(0, "must be >= 0")},
      {.name = "nu",
       .member = &C::nu,
       .json = "nu_m2_s",
       .help = "kinematic viscosity for laminar, m^2/s",
       .check = at_least(0, "must be >= 0, m^2/s"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "viscosity_wall_factor",
       .member = &C::viscosity_wall_factor,
       .json = "viscosity_wall_factor",
       .help = "factor on the viscosity of liquid-wall pairs (DualSPHysics ViscoBoundFactor; 1 = paper)",
       .check = at_least(0, "must be >= 0 (1 = the paper's)")},
      {.name = "viscosity_sound_speed",
       .member = &C::viscosity_sound_speed,
       .json = "viscosity_sound_speed",
       .help = "sound speed of the viscous term: local c0 (rho/rho0)^3 (SPHysics) | constant c0",
       .check = one_of({"local", "constant"}, "must be 'local' or 'constant'"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
  };
}

std::vector<ConfigField> correction_fields() {
  return {
      {.name = "delta",
       .member = &C::delta,
       .json = "delta",
       .help = "delta-SPH density diffusion (Molteni & Colagrossi 2009), 0 = off",
       .check = in_range(0, 1, "must be in [0, 1] (0 = off)")},
      {.name = "density_diffusion",
       .member = &C::density_diffusion,
       .json = "density_diffusion",
       .help = "the diffused density difference: molteni-colagrossi (rho_a - rho_b) | fourtakas (minus its "
               "hydrostatic part, Fourtakas et al. 2019)",
       .check = one_of({"molteni-colagrossi", "fourtakas"}, "must be 'molteni-colagrossi' or 'fourtakas'")},
      {.name = "shepard_every",
       .member = &C::shepard_every,
       .json = "shepard_every",
       .help = "Shepard density filter every N steps (0 = off)",
       .check = at_least(0, "must be >= 0 (0 = off)"),
       .cli = "--shepard"},
      {.name = "xsph",
       .member = &C::xsph,
       .json = "xsph",
       .help = "XSPH epsilon (0 = off)",
       .check = in_range(0, 1, "must be in [0, 1]")},
      {.name = "tensile",
       .member = &C::tensile,
       .json = "tensile",
       .help = "tensile correction (Monaghan 2000): auto (on with cubic-spline) | on | off",
       .check = one_of({"auto", "on", "off"}, "must be auto, on or off"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "integrator",
       .member = &C::integrator,
       .json = "integrator",
       .help = "predictor-corrector | symplectic | verlet (one rate evaluation per step, as DualSPHysics)",
       .check = one_of({"predictor-corrector", "symplectic", "verlet"},
                       "must be 'predictor-corrector', 'symplectic' or 'verlet'")},
      {.name = "cylinder_liquid",
       .member = &C::cylinder_liquid,
       .json = "cylinder_liquid",
       .help = "cylinder liquid placement: rings (conforming to the ring walls) | cartesian (paper)",
       .check = one_of({"rings", "cartesian"}, "must be 'rings' or 'cartesian'")},
      {.name = "precision",
       .member = &C::precision,
       .json = "precision",
       .help = "pair arithmetic: single (float, positions stay double) | double",
       .check = one_of({"single", "double"}, "must be 'single' or 'double'"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
  };
}

std::vector<ConfigField> step_fields() {
  return {
      {.name = "cfl",
       .member = &C::cfl,
       .json = "cfl",
       .help = "Courant number",
       .check = above_up_to(0, 1, "must be in (0, 1]")},
      {.name = "first_dt",
       .member = &C::first_dt,
       .json = "first_dt_s",
       .help = "first time step, s",
       .check = positive("must be positive, s"),
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "boundary",
       .member = &C::boundary,
       .json = "boundary",
       .help = "wall model: dynamic (Crespo et al. 2007, the paper's) | adami (Adami, Hu & Adams 2012: wall "
               "pressure extrapolated from the liquid)",
       .check = one_of({"dynamic", "adami"}, "must be 'dynamic' or 'adami'")},
      {.name = "boundary_layers",
       .member = &C::boundary_layers,
       .json = "boundary_layers",
       .help = "boundary particle layers (1 .. ceil(2h/dx))",
       .also =
           [](const C& c) {
             const int max_layers = static_cast<int>(std::ceil(2.0 * c.smoothing_length() / c.dx - 1e-9));
             require(c.boundary_layers >= 1 && c.boundary_layers <= max_layers, "boundary_layers",
                     fmt::format("must be in [1, ceil(2h/dx) = {}]", max_layers));
           }},
      {.name = "wall_impedance",
       .member = &C::wall_impedance,
       .json = "wall_impedance",
       .help = "Adami walls: factor on the acoustic pressure rho0 c0 u_n of liquid closer than dx to a wall "
               "particle approaching the wall at u_n (0 = off)",
       .check = at_least(0, "must be >= 0"),
       .also =
           [](const C& c) {
             require(c.wall_impedance == 0.0 || c.boundary == "adami", "wall_impedance",
                     "needs boundary = adami (a dynamic boundary's pressure comes from its own density)");
           }},
      {.name = "wall_occupancy",
       .member = &C::wall_occupancy,
       .json = "wall_occupancy",
       .help = "Adami walls: the share of the liquid's own pressure term a wall particle carries: full "
               "(Adami et al. 2012) | liquid (by the liquid in its support against a full tank's: none "
               "above the surface, where the wall otherwise holds the contact line down; docs/solver.md "
               "section 8)",
       .check = one_of({"full", "liquid"}, "must be 'full' or 'liquid'"),
       .also =
           [](const C& c) {
             require(c.wall_occupancy == "full" || c.boundary == "adami", "wall_occupancy",
                     "needs boundary = adami (a dynamic boundary particle has no liquid-side pressure)");
           }},
      {.name = "initial_tilt",
       .member = &C::initial_tilt,
       .json = "initial_tilt_m",
       .help = "initial first-mode wall amplitude A, m (free decay)",
       .also =
           [](const C& c) {
             const double a = std::abs(c.initial_tilt);
             require(std::isfinite(c.initial_tilt) && a < 0.5 * c.fill && a < c.tank.height - c.fill,
                     "initial_tilt", "must be smaller than half the fill and than the freeboard");
           },
       .study = StudyUse::PerCase,
       .study_note = "periods.free_decay_amplitude for the free-decay runs, 0 for the cases"},
      {.name = "packing",
       .member = &C::packing,
       .json = "packing",
       .help =
           "initial liquid arrangement: lattice (the paper's) | relaxed (the accurate set's in 3D: the "
           "lattice moved, before t = 0, to where the forces balance its hydrostatic load, so that a still "
           "tank stays still; a still surface only: with an initial tilt the lattice; run.json says whether "
           "it converged; docs/solver.md section 8)",
       .check = one_of({"lattice", "relaxed"}, "must be 'lattice' or 'relaxed'")},
  };
}

}  // namespace

std::vector<ConfigField> formulation_fields() {
  std::vector<ConfigField> v = kernel_and_state_fields();
  for (auto part : {viscosity_fields(), correction_fields(), step_fields()})
    v.insert(v.end(), part.begin(), part.end());
  return v;
}

namespace {

std::vector<ConfigField> resource_fields() {
  return {
      {.name = "threads",
       .member = &C::threads,
       .json = "threads",
       .help = "threads (0 = all cores)",
       .check = at_least(0, "must be >= 0 (0 = all cores)"),
       .affects = Affects::Nothing,
       .study = StudyUse::PerCase,
       .study_note = "the study's --threads, shared by the cases running at once"},
      {.name = "checkpoint_minutes",
       .member = &C::checkpoint_minutes,
       .json = "checkpoint_minutes",
       .help = "wall minutes between checkpoints",
       .check = at_least(0, "must be >= 0"),
       .affects = Affects::Nothing,
       // A study runs many long cases unattended: an interruption there loses at most 5 wall minutes per
       // running case. Every built-in preset sets its own (presets.cpp).
       .study_default = "5.0"},
      {.name = "max_memory_fraction",
       .member = &C::max_memory_fraction,
       .json = "max_memory_fraction",
       .help = "refuse runs whose memory estimate exceeds this fraction of physical memory",
       .check = above_up_to(0, 1, "must be in (0, 1]"),
       .affects = Affects::Nothing,
       .study = StudyUse::Default,
       .study_note = kStudyRunsDefault},
      {.name = "out_dir",
       .member = &C::out_dir,
       .json = "out_dir",
       .help = "output folder",
       .also = [](const C& c) { require(!c.out_dir.empty(), "out_dir", "must not be empty"); },
       .affects = Affects::Nothing,
       .study = StudyUse::PerCase,
       .study_note = "OUT/cases/CASE, OUT/freedecay/TANK-FILL",
       .cli = "--out"},
  };
}

std::vector<ConfigField> run_fields() {
  return {
      {.name = "resume",
       .member = &C::resume,
       .json = "resume",
       .help = "continue from DIR/checkpoint.bin",
       .affects = Affects::Nothing,
       .study = StudyUse::PerCase,
       .study_note = "when the case's checkpoint was written for the same task input hash"},
      {.name = "packing_state",
       .member = &C::packing_state,
       .json = "packing_state",
       .help =
           "relaxed packing: a file of the relaxed liquid state shared by runs of the same tank, fill, dx "
           "and physics; read when it holds this run's, else relaxed and written there",
       .also =
           [](const C& c) {
             require(c.packing_state.empty() || c.packing == "relaxed", "packing_state",
                     "needs packing 'relaxed'");
           },
       // The state read is the one this run would relax to (packing_key; test_relaxed.cpp).
       .affects = Affects::Nothing,
       .study = StudyUse::PerCase,
       .study_note = "OUT/packing/TANK-FILL.bin, written by the packing/TANK-FILL task the cases share"},
      {.name = "quiet",
       .member = &C::quiet,
       .json = "quiet",
       .help = "no progress line",
       .affects = Affects::Nothing,
       .study = StudyUse::PerCase,
       .study_note = "always: the study reports progress itself"},
      {.name = "track_displacement",
       .member = &C::track_displacement,
       .json = "track_displacement",
       .help = "keep initial positions; health.csv then reports the max displacement",
       .study = StudyUse::Default,
       .study_note = "a diagnostic of slosh simulate and slosh verify"},
  };
}

}  // namespace

std::vector<ConfigField> execution_fields() {
  std::vector<ConfigField> v = resource_fields();
  for (auto& f : run_fields()) v.push_back(std::move(f));
  return v;
}

}  // namespace slosh::solver::detail
