// The probes of the bad-input catalogue (docs/reliability.md, one row each, same ids and order).
#include "catalogue.hpp"

#include <sys/stat.h>

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "slosh/common/io.hpp"
#include "study_text.hpp"

namespace slosh::test {
namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { write_text_atomic(p, text); }

std::string at2(const std::string& npts_dt, const std::string& data) {
  return "PEER NGA STRONG MOTION DATABASE RECORD\nTest, 1/1/2000, STA, 0\nACCELERATION TIME SERIES IN UNITS "
         "OF G\n" +
         npts_dt + "\n" + data;
}

std::string good_at2(std::size_t n) {
  std::string data;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.02 * static_cast<double>(i);
    data += fmt::format("{:15.7E}{}", 0.3 * std::exp(-0.2 * t) * std::sin(6.0 * t), i % 5 == 4 ? "\n" : "");
  }
  return at2(fmt::format("NPTS= {}, DT= 0.02 SEC", n), data + "\n");
}

std::string tiny_study(double window_s, double motion_s, const std::string& extra) {
  return fmt::format(R"([study]
name = "tiny"
[[tank]]
name = "rect"
spec = "box:L=1,B=1,H=1"
[fills]
cases = [0.5]
periods = [0.5]
[[motion]]
name = "m"
synth = {{ magnitude = 6.0, distance_km = 10, seed = 1, duration = {} }}
[processing]
spectrum_periods = "0.05:5:20"
[solver]
dim = 2
dx = 0.1
window = {}
window_start = "0"
pressure_times = [0.1]
checkpoint_minutes = 0.01
[periods]
damping_check = false
[outputs]
plots = false
{})",
                     motion_s, window_s, extra);
}

namespace {

using slosh::test::with;
const std::string& kStudy = slosh::test::kSmallStudy;  // line numbers in messages count from its first

const std::string kData = "  1.0E-01 -2.0E-01  3.0E-01  4.0E-01\n";
const std::string kSim = "simulate --tank box:L=1,B=1,H=1 --fill 0.5 --dim 2 --dx 0.1 --quiet";

// Setup steps.
auto file(std::string name, std::string text) {
  return [name, text](const fs::path& d) { write(d / name, text); };
}
auto record_and(std::string name, std::string text) {  // r.AT2 (a good record) and one more file
  return [name, text](const fs::path& d) {
    write(d / "r.AT2", good_at2(200));
    if (!name.empty()) write(d / name, text);
  };
}
auto study(std::string text) { return file("s.toml", std::move(text)); }

// Records.
void add_records(std::vector<Probe>& p) {
  p.push_back({"record-inf-value",
               "record",
               "spectrum {dir}/inf.AT2 --scale-pga 0.6g",
               2,
               {"{dir}/inf.AT2:5: value '1e999' is not a finite number"},
               {},
               file("inf.AT2", at2("NPTS=      4, DT=   0.005 SEC", "  1.0E-01 1e999  3.0E-01  4.0E-01\n"))});
  p.push_back({"record-inf-value-csv",
               "record",
               "record info {dir}/inf.csv",
               2,
               {"{dir}/inf.csv:2: value '1e999' is not a finite number"},
               {},
               file("inf.csv", "time,acc (g)\n0,1e999\n0.01,0.2\n")});
  p.push_back({"record-fortran-d-dt",
               "record",
               "record info {dir}/d.AT2",
               0,
               {},
               {"dt_s: 0.02\n"},
               file("d.AT2", at2("NPTS=  4, DT= .2000D-01 SEC", kData))});
  p.push_back({"record-dt-malformed",
               "record",
               "record info {dir}/dd.AT2",
               2,
               {"{dir}/dd.AT2:4: DT = '0.02.5' is not a number"},
               {},
               file("dd.AT2", at2("NPTS=  4, DT= 0.02.5 SEC", kData))});
  p.push_back({"record-dt-zero",
               "record",
               "spectrum {dir}/d0.AT2",
               2,
               {"{dir}/d0.AT2:4: DT = 0 s: the sample interval must be positive"},
               {},
               file("d0.AT2", at2("NPTS=  4, DT= 0 SEC", kData))});
  p.push_back({"record-npts-huge",
               "record",
               "record info {dir}/n.AT2",
               2,
               {"{dir}/n.AT2:4: NPTS = 1000000000000 but the rest of the file can hold at most 19 values"},
               {},
               file("n.AT2", at2("NPTS= 1000000000000, DT= 0.01 SEC", kData))});
  p.push_back({"record-npts-overflow",
               "record",
               "record info {dir}/n.AT2",
               2,
               {"{dir}/n.AT2:4: NPTS = 100000000000000000000000000 but the rest of the file"},
               {},
               file("n.AT2", at2("NPTS= 100000000000000000000000000, DT= 0.01 SEC", kData))});
}

// Record paths that are no regular file, and a one-column record's --dt.
void add_record_paths(std::vector<Probe>& p) {
  p.push_back({"record-fifo",
               "record",
               "record info {dir}/rec.fifo",
               2,
               {"{dir}/rec.fifo: not a regular file but a FIFO"},
               {},
               [](const fs::path& d) { ::mkfifo((d / "rec.fifo").c_str(), 0600); }});
  p.push_back(
      {"record-directory", "record", "record info {dir}", 2, {"{dir}: not a regular file but a directory"}});
  p.push_back(
      {"record-dev-zero", "record", "spectrum /dev/zero", 2, {"/dev/zero: not a regular file but a device"}});
  p.push_back({"record-option-dt-zero",
               "record",
               "record info {dir}/one.txt --units g --dt 0",
               2,
               {"--dt: the sample interval = 0 s is outside the sample intervals accepted"},
               {},
               file("one.txt", "0.1\n0.2\n-0.3\n")});
}

// Spectra: periods beyond the record's range, counts, sub-step overflow.
void add_spectra(std::vector<Probe>& p) {
  for (const char* t : {"1e-6", "1e-9", "1e-20", "1e-100", "1e-300", "1e9"})
    p.push_back({fmt::format("spectrum-period-{}", t),
                 "spectrum",
                 fmt::format("spectrum {{dir}}/r.AT2 --periods {}", t),
                 2,
                 {fmt::format("--periods {} for {{dir}}/r.AT2: period", t),
                  "is outside the range this record supports, 0.002 to 400 s"},
                 {},
                 record_and("", "")});
  p.push_back({"spectrum-period-count",
               "spectrum",
               "spectrum {dir}/r.AT2 --periods 0.01:10:100000000",
               2,
               {"--periods 0.01:10:100000000: count 100000000 is more than the 10000 periods accepted"},
               {},
               record_and("", "")});
  p.push_back({"spectrum-scale-pga-zero",
               "spectrum",
               "spectrum {dir}/r.AT2 --scale-pga 0",
               2,
               {"--scale-pga 0: must be a positive acceleration"},
               {},
               record_and("", "")});
}

// The command line: every usage error exits 2 (CLI11's own codes are 104-114).
void add_command_line(std::vector<Probe>& p) {
  p.push_back({"cli-missing-argument", "cli", "spectrum", 2, {"RECORD is required"}});
  p.push_back({"cli-not-a-number", "cli", "simulate --dx abc", 2, {"--dx"}});
  p.push_back({"cli-unknown-option",
               "cli",
               "record info {dir}/r.AT2 --bogus",
               2,
               {"--bogus"},
               {},
               record_and("", "")});
  p.push_back({"cli-unknown-subcommand",
               "cli",
               "frobnicate",
               2,
               {"unknown command 'frobnicate' (commands: spectrum,"}});
  p.push_back({"cli-missing-subcommand", "cli", "record", 2, {"subcommand"}});
  p.push_back({"cli-excluded-options", "cli", "simulate --resume --force", 2, {"excludes"}});
}

// Simulate.
void add_simulate(std::vector<Probe>& p) {
  p.push_back({"simulate-scale-pga-zero",
               "simulate",
               kSim + " --motion {dir}/r.AT2 --scale-pga 0 --out {dir}/run",
               2,
               {"--scale-pga 0: must be a positive acceleration"},
               {},
               record_and("", "")});
  p.push_back({"simulate-scale-pga-negative",
               "simulate",
               kSim + " --motion {dir}/r.AT2 --scale-pga -1g --out {dir}/run",
               2,
               {"--scale-pga -1g: must be a positive acceleration"},
               {},
               record_and("", "")});
  p.push_back({"simulate-start-past-end",
               "simulate",
               kSim + " --motion {dir}/r.AT2 --start 1e6 --out {dir}/run",
               2,
               {"start: 1000000 s is at or past the end of the motion, which is 3.98 s long"},
               {},
               record_and("", "")});
  p.push_back({"simulate-start-runs-past-end",
               "simulate",
               kSim + " --motion {dir}/r.AT2 --start 3.9 --duration 0.2 --out {dir}/run",
               0,
               {"WARNING: --start 3.9 s + --duration 0.2 s runs past the end of the motion (3.98 s long)"},
               {"status: completed"},
               record_and("", "")});
  p.push_back({"simulate-count-only-tiny-dx",
               "simulate",
               "simulate --dx 1e-4 --count-only",
               2,
               {"dx: 0.0001 m would place about 1.8e+13 liquid particles", "use a larger dx"}});
  p.push_back(
      {"simulate-out-holds-run",
       "simulate",
       kSim + " --motion none --initial-tilt 0.05 --out {dir}/run",
       2,
       {"--out {dir}/run: already holds a run (", "give --resume to continue it, --force to replace it"},
       {},
       [](const fs::path& d) {
         write(d / "run/probes.csv", "t_s\n0\n");
         write(d / "run/run.json", "{\"status\": \"completed\"}\n");
       },
       "",
       {"run/probes.csv", "run/run.json"}});
}

// Outputs.
void add_outputs(std::vector<Probe>& p) {
  p.push_back({"output-equals-record",
               "output",
               "spectrum {dir}/r.AT2 --out {dir}/r.AT2",
               2,
               {"--out {dir}/r.AT2: is the input RECORD {dir}/r.AT2; refusing to overwrite an input"},
               {},
               record_and("", ""),
               "",
               {"r.AT2"}});
  p.push_back({"output-same-as-plot",
               "output",
               "spectrum {dir}/r.AT2 --out {dir}/x --plot {dir}/x",
               2,
               {"--out {dir}/x and --plot {dir}/x name the same file"},
               {},
               record_and("", "")});
  p.push_back({"output-folder-with-slash",
               "output",
               "spectrum {dir}/r.AT2 --out {dir}/sub/",
               2,
               {"--out {dir}/sub/: is a folder; give a file name (e.g. {dir}/sub/out.csv)"},
               {},
               record_and("", "")});
  p.push_back({"output-stdout-full",
               "output",
               "record info {dir}/r.AT2",
               1,
               {"writing to standard output failed: No space left on device"},
               {},
               record_and("", ""),
               "/dev/full"});
}

// Study files (--dry-run checks everything the run would).
void add_studies(std::vector<Probe>& p) {
  p.push_back({"study-fill-negative",
               "study",
               "study {dir}/s.toml --dry-run",
               2,
               {"s.toml:7: fills.cases[1]: fill depth -2 m must be positive (tank 'rect', line 3)"},
               {},
               study(with(kStudy, "cases = [2.0]", "cases = [2.0, -2]"))});
  p.push_back({"study-fill-duplicate",
               "study",
               "study {dir}/s.toml --dry-run",
               2,
               {"s.toml:7: fills.cases: 2 m and 2 m are both 67 % of tank 'rect'"},
               {},
               study(with(kStudy, "cases = [2.0]", "cases = [2.0, 2.0]"))});
  p.push_back({"study-dx-zero-under-preset",
               "study",
               "study {dir}/s.toml --dry-run --preset quick",
               2,
               {"s.toml:12: solver.dx: must be positive (m)"},
               {},
               study(with(kStudy, "dx = 0.1", "dx = 0.0"))});
  p.push_back({"study-file-value-wins",
               "study",
               "study {dir}/s.toml --dry-run",
               0,
               {"(dx = 0.1 m,"},
               {},
               study(kStudy)});
  p.push_back({"study-given-preset-wins",
               "study",
               "study {dir}/s.toml --dry-run --preset quick",
               0,
               {"(dx = 0.15 m,"},
               {},
               study(kStudy)});
}

// Study values checked against the motion and the solver's own validation.
void add_study_values(std::vector<Probe>& p) {
  p.push_back({"study-periods-not-numbers",
               "study",
               "study {dir}/s.toml --dry-run",
               2,
               {"s.toml:14: processing.spectrum_periods: --periods abc: 'abc' is not a number"},
               {},
               study(kStudy + "[processing]\nspectrum_periods = \"abc\"\n")});
  p.push_back(
      {"study-periods-out-of-range",
       "study",
       "study {dir}/s.toml --dry-run",
       2,
       {"s.toml:14: processing.spectrum_periods = \"1e-6,1\" for motion 'm': period 1e-06 s is outside"},
       {},
       study(kStudy + "[processing]\nspectrum_periods = \"1e-6,1\"\n")});
  p.push_back({"study-solver-setting",
               "study",
               "study {dir}/s.toml --dry-run",
               2,
               {"s.toml:13: solver.coefh: must be in [0.5, 3] (case rect-67-m)"},
               {},
               study(kStudy + "coefh = 9\n")});
  p.push_back({"study-window-past-end",
               "study",
               "study {dir}/s.toml --dry-run",
               2,
               {"s.toml:13: solver.window_start: 1e6 s is past the end of motion 'm'"},
               {},
               study(kStudy + "window_start = \"1e6\"\n")});
  p.push_back(
      {"study-bad-record",
       "study",
       "study {dir}/s.toml --dry-run",
       2,
       {"s.toml:8: [[motion]] 'm': {dir}/bad.AT2:5: value '1e999' is not a finite number"},
       {},
       [](const fs::path& d) {
         write(d / "s.toml",
               with(kStudy, "synth = { magnitude = 6.0, distance_km = 10, seed = 1 }", "file = \"bad.AT2\""));
         write(d / "bad.AT2", at2("NPTS=      4, DT=   0.005 SEC", "  1.0E-01 1e999  3.0E-01  4.0E-01\n"));
       }});
}

std::vector<Probe> make() {
  std::vector<Probe> p;
  add_records(p);
  add_record_paths(p);
  add_spectra(p);
  add_command_line(p);
  add_simulate(p);
  add_outputs(p);
  add_studies(p);
  add_study_values(p);
  return p;
}

}  // namespace

const std::vector<Probe>& catalogue() {
  static const std::vector<Probe> all = make();  // immutable after first use
  return all;
}

const std::vector<std::string>& scenario_ids() {
  static const std::vector<std::string> ids = {
      "scenario-simulate-sigint",          "scenario-simulate-sigterm",
      "scenario-simulate-sigint-relaxing", "scenario-simulate-kill9-resume",
      "scenario-simulate-force",           "scenario-study-force-scratch",
      "scenario-study-damaged-case",       "scenario-study-failure-keeps-good",
      "scenario-study-sigint-report",      "scenario-study-readonly-quiet"};
  return ids;
}

}  // namespace slosh::test
