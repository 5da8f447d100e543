#pragma once
// `slosh verify`: a catalogue of verification cases (numerics against closed forms, published tables and
// published spectra), run concurrently on the pipeline's DAG runner (dag.hpp): one task per case, plus one
// task per SPH simulation that several cases share (a convergence study and the free-decay period of the
// same tank read the same runs). Each case returns rows; each row compares one measured value with one
// expected value under a stated tolerance and names where the expected value comes from.
//
// Outputs in OUT (default "verify-out"):
//   verify.json   the results (schema below; the study report reads it)
//   verify.html   one self-contained page: the table, and per case its rows and an embedded PNG plot
//   plots/<case>.png, cases/<case>/ (scratch of cases that run their own simulations), runs/<sim>/ (SPH
//   outputs: probes.csv, run.json, ...), manifest.json and .tasks/ (the DAG runner's, dag.hpp).
//
// verify.json schema ("slosh-verify/1"):
//   {
//     "schema": "slosh-verify/1",
//     "slosh_version": "0.1.0", "created": "2026-12-13T03:00:00Z" (UTC), "level": "quick" | "full",
//     "only": "PATTERN" (empty: all), "threads": 2, "seconds": 312.5 (wall time of the whole run),
//     "shared_dir": "/path", "shared_present": true,
//     "ok": true,                       // no case failed (skipped cases do not make it false)
//     "summary": {"cases": 20, "passed": 18, "failed": 0, "skipped": 2,
//                 "rows": 120, "rows_passed": 100, "rows_failed": 0, "rows_skipped": 10, "rows_info": 10},
//     "cases": [ {"id": "sph.box2d.decay", "group": "sph", "title": "...",
//                 "status": "passed" | "failed" | "skipped",
//                 "error": "" (why it failed or was skipped), "seconds": 12.3,
//                 "plot": "plots/sph.box2d.decay.png" (relative to OUT; "" when none),
//                 "settings": {...} (resolutions, tanks, amplitudes: what the case ran),
//                 "notes": ["..."] } ],
//     "rows": [ {"case": "sph.box2d.decay", "quantity": "free-decay period, dx = 0.05 m",
//                "measured": 1.998, "expected": 1.9903, (null when not a number, e.g. a skipped case)
//                "tolerance": 0.02, "check": "rel" | "abs" | "min" | "max" | "info",
//                "units": "s", "source": "docs/analytic.md §2.2 closed form; tolerance docs/solver.md §6 test
//                4", "status": "pass" | "fail" | "skipped" | "info", "note": ""} ]
//   }
//   check semantics: rel |m - e| <= tol |e|; abs |m - e| <= tol; min m >= e; max m <= e (tolerance unused,
//   0); info: reported only, never pass or fail (e.g. the damping ratio beside water's 0.5 %).
//   A case passes when it ran, none of its rows failed and at least one row was judged (pass).
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "slosh/common/gnuplot.hpp"
#include "slosh/pipeline/probes.hpp"
#include "slosh/solver/simulation.hpp"

namespace slosh::pipeline::verify {

using json = nlohmann::json;

enum class Level { Quick, Full };
std::string to_string(Level l);
/// "quick" | "full"; InputError otherwise.
Level parse_level(const std::string& s);

/// How a row's measured value is judged against its expected value (see the schema above).
enum class Check { Rel, Abs, AtLeast, AtMost, Info };
std::string to_string(Check c);  ///< "rel", "abs", "min", "max", "info"
/// The inverse of to_string(Check); InputError naming the word and the known ones otherwise.
Check parse_check(const std::string& s);

enum class Status { Pass, Fail, Skipped, Info };
std::string to_string(Status s);  ///< "pass", "fail", "skipped", "info"

using analysis::kNaN;

/// One comparison. `status` is set by judge() when the case finishes.
struct Row {
  std::string case_id;
  std::string quantity;  ///< what was measured, with its conditions ("bottom pressure at t = 2 s")
  double measured = kNaN;
  double expected = kNaN;
  double tolerance = 0.0;
  Check check = Check::Rel;
  std::string units;
  std::string source;  ///< where the expected value and the tolerance come from
  std::string note;
  Status status = Status::Fail;
};

/// Pass/fail of one row from its numbers (NaN measured or expected: fail, except Info rows).
Status judge(const Row& r);

/// Row builders (status filled by judge()).
Row rel_row(std::string quantity, double measured, double expected, double rtol, std::string units,
            std::string source);
Row abs_row(std::string quantity, double measured, double expected, double atol, std::string units,
            std::string source);
Row min_row(std::string quantity, double measured, double lower_bound, std::string units, std::string source);
Row max_row(std::string quantity, double measured, double upper_bound, std::string units, std::string source);
Row info_row(std::string quantity, double measured, double reference, std::string units, std::string source);

/// What a case returns.
struct CaseOutput {
  std::vector<Row> rows;
  std::optional<plot::Figure> figure;  ///< written to OUT/plots/<case>.png
  json settings = json::object();      ///< what it ran (resolutions, amplitudes, windows)
  std::vector<std::string> notes;
};

/// SPH probes read back from probes.csv and health.csv (slosh/pipeline/probes.hpp).
using analysis::Health;
using analysis::Probes;
using analysis::read_health;
using analysis::read_probes;

struct SimRun {
  std::string id;
  solver::SimulationConfig config;
  std::filesystem::path dir;
  Probes probes;
  Health health;
  json run_json = json::object();
  double wall_s = 0.0;
};

/// An SPH simulation a case needs; run as its own DAG task ("sim/<id>"), shared by id between cases.
struct SimRequest {
  std::string id;                   ///< file-name safe, unique per configuration ("box2d-decay-dx0.05")
  solver::SimulationConfig config;  ///< out_dir and threads are set by the runner
  /// Runs alone on all threads, after the other simulations and heavy cases (before the exclusive cases): for
  /// a run much longer than the rest, whose single-thread wall time would otherwise be the level's.
  bool whole_budget = false;
};

/// What a running case sees.
struct CaseEnv {
  Level level = Level::Quick;
  std::filesystem::path shared_dir;  ///< folder holding records/ and spectra-reference/
  std::filesystem::path work_dir;    ///< OUT/cases/<id>/ (created), for cases that run things themselves
  int threads = 1;
  const std::atomic<bool>* cancel = nullptr;
  std::map<std::string, SimRun> sims;  ///< the case's SimRequests, finished, by id
  std::filesystem::path shared(const std::string& rel) const { return shared_dir / rel; }
  const SimRun& sim(const std::string& id) const;
};

struct Case {
  std::string id;     ///< "group.name" ("sph.box2d.decay"); --only globs match it
  std::string group;  ///< "spectra", "analytic", "sph", "kobe"
  std::string title;
  std::vector<std::string> shared_files;  ///< needed under the shared dir; any missing: the case is skipped
  std::vector<SimRequest> sims;
  bool heavy = false;  ///< runs simulations itself (threads / resume cases)
  /// Runs after every simulation and every other heavy case has finished, one exclusive case at a time, so
  /// that a 2-thread run really gets two threads (the thread-equality case).
  bool exclusive = false;
  json settings = json::object();
  std::function<CaseOutput(const CaseEnv&)> run;
};

/// The catalogue of a level (every group). The quick level is what CI runs (budget: <= 8 min on 2 cores).
/// `shared`: where records are read from when the catalogue is built (empty: default_shared_dir()).
std::vector<Case> catalogue(Level level, const std::filesystem::path& shared = {});
/// The groups, each a self-contained list (used by catalogue()).
std::vector<Case> spectra_cases(Level level);
std::vector<Case> analytic_cases(Level level);
std::vector<Case> sph_cases(Level level);
std::vector<Case> kobe_cases(Level level, const std::filesystem::path& shared);
std::vector<Case> roof_cases(Level level, const std::filesystem::path& shared);

/// --only: a comma-separated list of globs (* and ?) matched against case ids; a pattern without * or ?
/// matches ids that contain it. Empty: everything.
bool matches_only(const std::string& case_id, const std::string& pattern);

/// --data: which cases by the data they read. "any" (default), "none" (only cases that need nothing under
/// the shared dir: they pass or fail in a clone without it), "shared" (only those that need it).
enum class DataFilter { Any, None, Shared };
DataFilter parse_data_filter(const std::string& s);  ///< the inverse of to_string
std::string to_string(DataFilter f);                 ///< "any", "none" or "shared"

struct VerifyOptions {
  Level level = Level::Quick;
  std::string only;
  DataFilter data = DataFilter::Any;
  std::filesystem::path out_dir = "verify-out";
  std::filesystem::path shared_dir;  ///< empty: env SLOSH_SHARED_DIR, else default_shared_dir()
  int threads = 0;                   ///< 0 = all cores
  bool quiet = false;
  bool force = false;  ///< rerun cases whose stamps would be reused (same binary, same inputs)
  bool plots = true;   ///< write PNGs (needs gnuplot)
};

/// The catalogue's cases that --only and --data select, in catalogue order.
std::vector<Case> select_cases(const VerifyOptions& o);

/// The shared dir when none is given: env SLOSH_SHARED_DIR, else the ../shared next to the source tree.
std::filesystem::path default_shared_dir();

struct CaseResult {
  std::string id, group, title;
  Status status = Status::Fail;  ///< Pass, Fail or Skipped
  std::string error;
  double seconds = 0.0;
  std::string plot;  ///< relative to OUT
  json settings = json::object();
  std::vector<std::string> notes;
  std::vector<Row> rows;
};

struct VerifyReport {
  Level level = Level::Quick;
  std::string only, created;
  int threads = 0;
  double seconds = 0.0;
  std::filesystem::path shared_dir;
  bool shared_present = false;
  std::vector<CaseResult> cases;
  bool ok() const;                    ///< no case failed
  std::size_t count(Status s) const;  ///< cases with this status
};

/// Case status from its rows (and a run error): Fail if error or any row fails, Pass if at least one row
/// passed and none failed, Fail when nothing was judged (a case that checks nothing is not a pass).
Status case_status(const std::vector<Row>& rows, const std::string& error);

/// Runs the cases (already filtered) on the DAG runner, writes verify.json and verify.html into
/// options.out_dir, and returns the report. Prints progress to stderr unless quiet.
VerifyReport run_cases(const std::vector<Case>& cases, const VerifyOptions& options);
/// catalogue(options.level), filtered by options.only, then run_cases(). InputError if nothing matches.
VerifyReport run_verify(const VerifyOptions& options);

/// The printed table (one line per row, grouped by case, then a summary line).
std::string format_table(const VerifyReport& report);
/// One row as a fixed-width table line.
std::string format_row(const Row& r);
/// The summary line: "verify quick: 20 cases: 18 passed, 0 failed, 2 skipped (312 s)".
std::string summary_line(const VerifyReport& report);
json to_json(const VerifyReport& report);
/// Reads verify.json back (InputError naming the file on a schema mismatch).
VerifyReport report_from_json(const json& j);
std::string to_html(const VerifyReport& report, const std::filesystem::path& out_dir);
/// Process exit status: 0 when ok (skips allowed), else 1.
int exit_code(const VerifyReport& report);

}  // namespace slosh::pipeline::verify
