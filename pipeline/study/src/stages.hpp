#pragma once
// Internal: the stages of `slosh study` as task factories on the generic runner (dag.hpp), and the small
// helpers they share. Task ids: motion/NAME, spectrum/NAME, periods, freedecay/TANK-FILL,
// packing/TANK-FILL (solver.packing = "relaxed"), analytic/CASE, sph/CASE, compare/CASE, table1..3,
// plot/figN, report. CASE = TANK-FILL%-MOTION.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "slosh/pipeline/analysis.hpp"
#include "slosh/pipeline/dag.hpp"
#include "slosh/pipeline/study.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::pipeline::detail {

using analysis::Csv;
using analysis::kNaN;
using analysis::read_csv;

/// Where the stages find their inputs.
struct StageEnv {
  Study study;
  std::vector<std::filesystem::path> records_dirs;  ///< --records DIR (in order)
  std::filesystem::path verify_json;  ///< a verify.json to include ("" = OUT/verify.json if present)
  int threads = 2;                    ///< the run's thread budget (for the report)
};

/// One tank x fill x motion case of a study (the CASE of the task ids).
struct StudyCase {
  std::string tank, motion;  ///< names
  double fill = 0.0;         ///< m
  std::string pct;           ///< "67"
  std::string id() const { return tank + "-" + pct + "-" + motion; }
};
std::vector<StudyCase> study_cases(const Study& s);

/// The study's solver configuration for one tank and fill: every solver.NAME key (SolverSettings::config),
/// the probe lines from solver.probe_inset_h; the stages add the motion, window and pressure times.
solver::SimulationConfig base_config(const Tank& tank, double fill, const SolverSettings& s);
/// Runs the solver in OUT/rel_dir, resuming from a checkpoint written for the same input hash; from scratch
/// under --force, or when the files beside the checkpoint no longer match it (a damaged case).
solver::RunSummary run_solver(Context& c, solver::SimulationConfig cfg, const std::string& rel_dir);
/// The study's solver.* settings (the SPH tasks' hashed inputs).
json solver_inputs(const Study& st);

/// With solver.packing = "relaxed" the runs of one tank and fill start from one relaxed state, the
/// packing/TANK-FILL task's file OUT/packing_file() (the relaxation depends on neither the motion nor the
/// window: solver::packing_key); add_packing_task adds that task once.
bool shares_packing(const Study& st);
std::string packing_id(const Study& st, const std::string& tank, double fill);
std::string packing_file(const Study& st, const std::string& tank, double fill);
void add_packing_task(TaskGraph& g, const Study& st, const std::string& tank, double fill);

/// The study's SPH free-decay runs (tank name, fill): every tank at every period fill with
/// periods.sph_free_decay, else with periods.damping_check the first tank at the first case fill, else none.
/// The period tasks, the work estimate and the preflight all take this one list.
std::vector<std::pair<std::string, double>> free_decay_runs(const Study& st);
/// A free-decay run: the case settings released from the tilt periods.free_decay_amplitude, no motion; with
/// a relaxed packing (which has no tilted rest state) a resonant pulse from rest instead (stage_periods.cpp).
solver::SimulationConfig free_decay_config(const Study& st, const std::string& tank, double fill);
std::string free_decay_id(const Study& st, const std::string& tank, double fill);

/// The stages (each adds its tasks; ids as in the header comment).
void add_motion_tasks(TaskGraph& g, const StageEnv& env);
void add_period_tasks(TaskGraph& g, const StageEnv& env);
void add_case_tasks(TaskGraph& g, const StageEnv& env);
void add_table_tasks(TaskGraph& g, const StageEnv& env);
void add_plot_tasks(TaskGraph& g, const StageEnv& env);
void add_report_task(TaskGraph& g, const StageEnv& env);

/// Per case: particle counts, a time-step estimate (for the ETA printed before a run) and the resolution
/// limit of the case ("" if none).
json sph_plan(const Study& st);
/// Estimated particle-steps of the heavy tasks of `g` (sph/CASE, freedecay/TANK-FILL), from the study
/// alone (for --plan, --shard and the ETA over ranks).
WorkEstimate heavy_work(const Study& st, const TaskGraph& g);

/// Why a case's roof interaction is not resolved ("not resolved at dx = 0.2 m: 2h = 0.64 m > freeboard
/// 0.15 m"), or "" when the freeboard is at least 2h: closer, the roof particles' kernels reach the still
/// water surface and push on it from t = 0.
std::string resolution_limit(double freeboard, double h, double dx);

/// Why a case's numbers are not to be trusted because liquid left the tank for a time ("3 liquid particles
/// beyond the tank's inner surface at times ..."), or "" when none did: `outside_max` is the largest count of
/// health.csv's `outside` over the run (docs/solver.md section 3, must stay 0).
std::string containment_limit(double outside_max);

/// What the stages would reject, checked before anything runs (and by --dry-run). Motions: each record
/// reads, the filter suits its sampling, every spectrum period lies in the record's range, the window
/// starts inside it. SPH: every case's and free-decay run's solver configuration. Errors name the study
/// file, line and key.
void preflight_motions(const StageEnv& env);
void preflight_sph(const Study& st);

/// The paper's published values (docs/study.md §6), keyed "rect/northridge" etc. NaN where none.
double paper_table1(const std::string& tank_label, const std::string& motion);
double paper_table2(const std::string& tank_label, const std::string& pct);
struct PaperT3 {
  double amplitude_m = 0, roof_kN = 0;
  bool found = false;
};
PaperT3 paper_table3(const std::string& tank_label, const std::string& pct, const std::string& motion);

/// "0.7517" / "—" for NaN; fixed digits.
std::string num(double v, int digits);

/// The settings the presets cannot resolve, and the numerical damping note, for tables and the report.
std::string resolution_notes(const Study& s);

}  // namespace slosh::pipeline::detail
