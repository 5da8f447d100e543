#pragma once
// The WCSPH state and its time step (docs/solver.md sections 1, 2 and 5), templated on the dimension D.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geometry.hpp"
#include "pairs.hpp"
#include "particles.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::solver::detail {

/// Per-block results of one rate evaluation, combined in block order.
struct EvalStats {
  double max_mu = 0.0, max_acc = 0.0, max_u = 0.0, de = 0.0;
  double wall_fx = 0.0;  ///< x force of the liquid on all boundary particles (base shear), N (N/m in 2D)
  double roof_fz = 0.0;  ///< vertical force of the liquid on the roof particles, positive upward
  std::size_t nonfinite = 0;
};

/// Extremes and impulse of a force over one output interval, from its value at every time step (an impact
/// lasts milliseconds: one sample per interval misses it, docs/solver.md section 3).
struct ForceWindow {
  double hi = -std::numeric_limits<double>::infinity();
  double lo = std::numeric_limits<double>::infinity();
  double impulse = 0.0;  ///< sum of F dt over the steps, N s
  /// The force F of one step of length dt.
  void add_step(double F, double dt) {
    add_sample(F);
    impulse += F * dt;
  }
  /// A value seen without a duration (the sample at the output time).
  void add_sample(double F) {
    hi = std::max(hi, F);
    lo = std::min(lo, F);
  }
  double peak_abs() const { return std::max(std::abs(hi), std::abs(lo)); }
};

template <int D>
using Rows = std::array<std::size_t, 2 * Grid<D>::kRows>;

/// Runs op over the neighbour rows of one cell, from the particles indexed by `start` (fstart or bstart).
/// (Cutting the rows per particle to the sphere of reach halves the candidates but measured 15 % slower:
/// short ranges.)
template <int D, bool Moving, class P, class Op, class Acc>
[[gnu::always_inline]] inline void gather(const Grid<D>& grid, const Rows<D>& rows,
                                          const std::vector<std::uint32_t>& start,
                                          const std::array<const P*, D>& xb, const std::array<P, D>& xa,
                                          P rc2, const Op& op, Acc& acc,
                                          Compaction how = Compaction::Portable) {
  Rows<D> rg;
  grid.ranges(rows, start, rg);
  for_ranges<D, Moving, Grid<D>::kRows>(xb, rg, Grid<D>::kRows, xa, rc2, op, acc, how);
}

/// The half stencil of liquid particle a of a cell with neighbour rows `rows`: the rows after the cell's own
/// (all of higher linear index) and, in its own row, the particles after a, so that each liquid pair is
/// visited once, from its lower-indexed particle; the op adds b's share to b (RateOp::scatter).
template <int D, class P, class Op, class Acc>
[[gnu::always_inline]] inline void gather_forward(const Grid<D>& grid, const Rows<D>& rows, std::size_t a,
                                                  const std::array<const P*, D>& xb,
                                                  const std::array<P, D>& xa, P rc2, const Op& op, Acc& acc,
                                                  Compaction how) {
  constexpr int kOwn = Grid<D>::kRows / 2;  // the row of the cell itself
  constexpr std::size_t kFwd = Grid<D>::kRows - kOwn;
  std::array<std::size_t, 2 * kFwd> rg;
  rg[0] = a + 1, rg[1] = grid.fstart[rows[2 * kOwn + 1] + 1];
  for (int r = kOwn + 1; r < Grid<D>::kRows; ++r)
    rg[2 * (r - kOwn)] = grid.fstart[rows[2 * r]], rg[2 * (r - kOwn) + 1] = grid.fstart[rows[2 * r + 1] + 1];
  for_ranges<D, true, kFwd, true>(xb, rg, kFwd, xa, rc2, op, acc, how);
}

// The pair loops (rate_cells, wall_cells) are compiled for AVX-512 and AVX2 besides the portable baseline and
// the best the CPU supports is chosen at load time (GCC function multi-versioning), unless the whole build
// targets the build machine (SLOSH_NATIVE). All variants sum in the same order; they may differ in the last
// bits (FMA contraction).
#if defined(SLOSH_DISPATCH) && defined(__x86_64__) && defined(__GNUC__)
#define SLOSH_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SLOSH_CLONES
#endif

/// A corrective Verlet step every 10 steps (verlet.cpp). DualSPHysics' default is 40; at 40 the resonant
/// pulse on the accurate formulation (3D box, dx 0.2 m) went unstable at t = 5.5 s (the density range grew
/// from 3 s on); at 10 its period and damping are the predictor-corrector's to 1e-4 (sph.box3d.pulse-verlet).
inline constexpr std::uint64_t kVerletSteps = 10;
inline constexpr std::size_t kCellGrain = 64;  ///< cells per parallel block (fixed: thread-independent)
/// The relaxed packing (relax.cpp) stops when no liquid acceleration exceeds this many g, or after
/// kRelaxMaxIterations rate evaluations (run.json records which; at the cap it returns the state of the
/// lowest residual it passed). The cap: at the set's h = 1.59 dx the rest cases of `slosh verify` converge in
/// 3 547 (box 1 x 0.6 m) and 3 247 (cylinder R = 0.6 m) iterations at dx 0.1 m, the study's box and cylinder
/// in 7 477 and 7 623 at dx 0.2 m (FIRE; the damped dynamics before it took 14 231 and 43 766 in the first
/// two and reached the cap in the study's box).
inline constexpr double kRelaxTolerance = 2e-5;
inline constexpr int kRelaxMaxIterations = 60000;

/// What the relaxed packing did (relax.cpp; run.json "packing").
struct Relaxation {
  bool applied = false, converged = false;
  bool read = false;         ///< read from SimulationConfig::packing_state, not relaxed in this run
  bool interrupted = false;  ///< stopped by the cancel flag: the liquid's state is not a start
  int iterations = 0;        ///< rate evaluations
  double residual = 0.0;     ///< the largest liquid acceleration left, m/s^2
};

Params make_params(const SimulationConfig& c, const TankModel& m);

template <int D>
class Sim {
 public:
  Sim(const SimulationConfig& config, bool allocate = true);

  // --- state (checkpointed: t, dt, step, thermal, bad_since, the force windows, the particle arrays)
  double t = 0.0, dt = 0.0;
  std::uint64_t step = 0;
  double thermal = 0.0;     ///< integrated thermal energy of the liquid (diagnostic), J (J/m in 2D)
  double bad_since = -1.0;  ///< time since which some density is outside [0.9, 1.1] rho0, -1 if none
  ForceWindow roof_window, shear_window;  ///< since the last probe row (RunFiles resets them)
  Relaxation relaxation;                  ///< of the initial packing (checkpointed with the state)

  SimulationConfig cfg;
  TankModel model;
  Params p;
  Kernel<D> ker;
  Fluid<D> f;
  Boundary<D> bd;
  Grid<D> grid;
  std::vector<EvalStats> blocks;
  EvalStats last;  ///< stats of the last evaluation

  /// One time step of length h (the caller shortens it only to land on the run's end); ag_n and ag_half are
  /// the ground accelerations at t and t + h/2, m/s^2.
  void advance(double h, double ag_n, double ag_half);
  /// The Verlet step (verlet.cpp): one evaluation at t, ground acceleration ag there.
  void advance_verlet(double h, double ag);
  /// Counting sort of the liquid by cell; `mid_step` also permutes the start-of-step copies (with Verlet v_n
  /// and rho_n, the state at n - 1, always).
  void sort_fluid(bool mid_step);
  /// Re-sort if any particle may have moved more than skin/2 since the last sort.
  void ensure_grid(bool mid_step) {
    if (2.0 * grid.disp > grid.skin) sort_fluid(mid_step);
  }
  /// Equation of state: p_rho2 = P/rho^2, cs for the liquid, and for the dynamic boundary's particles (Adami
  /// walls: wall_state() sets theirs); refreshes the liquid's float mirrors.
  void equation_of_state();
  /// With boundary "adami": every boundary particle's pressure and density from the liquid around it at
  /// ground acceleration ag (walls.cpp); call after equation_of_state(). Otherwise nothing.
  void wall_state(double ag);
  /// wall_occupancy "liquid": Boundary::wref and the occupancy ramp (walls.cpp), once after placement.
  void wall_reference();
  /// wall_impedance > 0: Boundary::normal (walls.cpp), once after sort_boundary().
  void wall_normals();
  /// Rates of all particles (liquid: a, drho, u; boundary: drho); returns the combined stats.
  EvalStats evaluate(double ag);
  /// The relaxed packing (relax.cpp): moves the liquid to where the forces vanish under the hydrostatic
  /// load, then sets the state at t = 0 (at rest, hydrostatic densities); after max_iterations rate
  /// evaluations without converging, the state of the lowest residual seen. Polls `cancel` every
  /// iteration: once it is set, returns at once with relaxation.interrupted and the liquid left mid-way.
  void relax(int max_iterations = kRelaxMaxIterations, const std::atomic<bool>* cancel = nullptr);
  /// The state at t = 0 from the liquid's positions and ids (relax() ends with it; a packing state read
  /// from a file starts with it): at rest, hydrostatic densities, displacements counted from here.
  void rest_state();
  /// Tait inverted at the hydrostatic pressure rho0 g head (0 above the surface), kg/m^3.
  double hydrostatic_rho(double head) const;
  /// Shepard filter of the liquid densities (docs/solver.md section 1).
  void shepard();
  /// The CFL time step from the last evaluation.
  double cfl_dt() const;
  /// Throws NumericalError if the state is unhealthy (NaN, escaped particle, density out of range long).
  void check_health();
  std::size_t memory_bytes() const { return f.bytes() + bd.bytes() + grid.bytes(); }
  double pressure(double rho) const;
  /// The equation of state of one particle: p_rho2 = P/rho^2 and its float record (rho, P/rho^2, c).
  void eos(double rho, double& p_rho2, float* rec) const;

  template <class Fn>
  void for_each_fluid_neighbour_row(const Vec<D>& x, Fn&& fn) const;

 private:
  void place();
  void setup_grid();
  void sort_boundary();
  template <KernelKind K>
  EvalStats evaluate_k(double ag);
  template <KernelKind K>
  void shepard_k();
  template <KernelKind K>
  void adami_k(double ag);
  void update(double hdt, double max_u, bool rates_at_start);
  void begin_step();
  void save_start();
  /// After a step of length h whose rates were `s`: the stats, thermal energy and force windows, the clock,
  /// the health check.
  void end_step(const EvalStats& s, double h);
  template <class Arr>
  void permute(Arr& arr, double pad);
};

/// The relaxed start of a run (packing.cpp): relax(), or the state in cfg.packing_state when it holds this
/// run's packing_key (else relax() and write it there). False when `cancel` stopped the relaxation: then
/// nothing is written and the state is not a start.
template <int D>
bool relaxed_start(Sim<D>& sim, const std::atomic<bool>* cancel = nullptr);

template <int D>
template <class Fn>
void Sim<D>::for_each_fluid_neighbour_row(const Vec<D>& x, Fn&& fn) const {
  std::array<int, D> c{};
  for (int d = 0; d < D; ++d) c[d] = grid.coord(x[d], d);
  if (!grid.interior(c)) return;
  std::array<std::size_t, 2 * Grid<D>::kRows> rows{};
  grid.rows(c, rows);
  for (int r = 0; r < Grid<D>::kRows; ++r) fn(grid.fstart[rows[2 * r]], grid.fstart[rows[2 * r + 1] + 1]);
}

}  // namespace slosh::solver::detail
