// `slosh simulate`: the SPH solver's command line, one option per field of SimulationConfig's table.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "commands.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"
#include "slosh/solver/simulation.hpp"
#include "slosh/spectra/record.hpp"

namespace slosh::app {

namespace {

struct SimulateArgs {
  solver::SimulationConfig cfg;
  std::string tank = solver::SimulationConfig{}.tank.spec(), motion, scale_pga;
  bool count_only = false, paper_counts = false, force = false;
  /// The config fields whose options were given (the formulation's settings skip them).
  std::vector<std::string> given;
};

namespace fs = std::filesystem;

/// The files a run writes into its folder (solver/src/run_files.cpp), the ones --force removes first.
bool is_run_file(const fs::path& p) {
  const std::string n = p.filename().string();
  return n == "probes.csv" || n == "health.csv" || n == "run.json" || n == "checkpoint.bin" ||
         n == "pressure_series.csv" || n == "vtk" ||
         (n.rfind("pressure_t", 0) == 0 && p.extension() == ".csv");
}

/// An --out folder that already holds a run is refused unless --resume (continue it) or --force (replace
/// it: its run files are removed first, so nothing of the old run is left mixed with the new one).
void prepare_out_dir(const SimulateArgs& a) {
  const fs::path& dir = a.cfg.out_dir;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(fmt::format("--out {}: is a file, not a folder", dir.string()));
  if (a.cfg.resume || !fs::is_directory(dir, ec)) return;
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (is_run_file(e.path())) old.push_back(e.path());
  if (old.empty()) return;
  if (!a.force)
    throw InputError(
        fmt::format("--out {}: already holds a run ({}); give --resume to continue it, --force to "
                    "replace it, or another folder",
                    dir.string(), old.front().filename().string()));
  for (const auto& p : old) fs::remove_all(p, ec);
}

solver::Excitation make_motion(const SimulateArgs& a) {
  if (a.motion == "none" || a.motion.rfind("harmonic:", 0) == 0) {
    if (!a.scale_pga.empty())
      throw InputError("--scale-pga: only applies to a record (harmonic motions give a0 directly)");
    return solver::Excitation::parse(a.motion);
  }
  spectra::Record rec = spectra::read_record(a.motion);
  std::string label = rec.path.filename().string();
  if (!a.scale_pga.empty()) {
    const double target = target_pga(a.scale_pga);
    const double peak = rec.accel.peak_abs();
    if (!(peak > 0.0)) throw InputError(where(a.motion, 0, "record is all zeros; cannot scale to a PGA"));
    for (double& v : rec.accel.values) v *= target / peak;
    label += fmt::format(" scaled to PGA {} m/s2", target);
  }
  return solver::Excitation::from_record(std::move(rec.accel), label);
}

void print_paper_counts() {
  // The paper's liquid particle counts at dx = 0.05 m (docs/study.md §6) beside this placement's.
  struct Row {
    const char* name;
    const char* tank;
    double fill;
    double paper;
  };
  const Row rows[] = {{"rectangular 67 %", "box:L=3,B=3,H=3", 2.0, 139240},
                      {"rectangular 95 %", "box:L=3,B=3,H=3", 2.85, 198417},
                      {"circular 67 %", "cylinder:R=1.744,H=3", 2.0, 151280},
                      {"circular 95 %", "cylinder:R=1.744,H=3", 2.85, 215574}};
  std::printf("%-18s %-22s %10s %10s %10s %8s\n", "tank", "spec", "liquid", "paper", "boundary", "diff");
  for (const auto& r : rows) {
    solver::SimulationConfig c;
    c.tank = Tank::parse(r.tank);
    c.fill = r.fill;
    c.dx = 0.05;
    const auto n = solver::count_particles(c);
    std::printf("%-18s %-22s %10zu %10.0f %10zu %+7.2f%%\n", r.name, r.tank, n.fluid, r.paper, n.boundary,
                100.0 * (static_cast<double>(n.fluid) - r.paper) / r.paper);
  }
}

void print_progress(const solver::Progress& p, double& last_print) {
  if (p.wall_s - last_print < 0.5 && p.t < p.duration) return;
  last_print = p.wall_s;
  const double rate = p.wall_s > 0 ? p.t / p.wall_s : 0.0;
  const double eta = rate > 0 ? (p.duration - p.t) / rate : 0.0;
  std::fprintf(stderr, "\rsimulate: t = %8.3f / %.3f s  steps %llu  %.1f steps/s  ETA %02d:%02d:%02d   ", p.t,
               p.duration, static_cast<unsigned long long>(p.steps),
               p.wall_s > 0 ? static_cast<double>(p.steps) / p.wall_s : 0.0, static_cast<int>(eta / 3600),
               static_cast<int>(eta / 60) % 60, static_cast<int>(eta) % 60);
  std::fflush(stderr);
}

/// --count-only: particle counts and the memory estimate, key: value lines.
void print_estimate(const solver::SimulationConfig& c) {
  const auto e = solver::estimate(c);
  std::printf(
      "liquid particles: %zu\nboundary particles: %zu\ntotal particles: %zu\nmemory estimate: %.1f MB "
      "(%.0f bytes/particle)\nsmoothing length h: %.6g m\n",
      e.particles.fluid, e.particles.boundary, e.particles.total(), e.bytes / 1e6, e.bytes_per_particle,
      c.smoothing_length());
}

/// A finished (or interrupted) run, key: value lines.
void print_summary(const solver::RunSummary& s) {
  std::printf(
      "status: %s\nliquid particles: %zu\nboundary particles: %zu\nsteps: %llu\nt_end_s: %.6f\n"
      "wall_s: %.1f\neta_abs_max_m: %.4f\nroof_force_max_N: %.1f\nprobes: %s\n",
      solver::to_string(s.status).c_str(), s.particles.fluid, s.particles.boundary,
      static_cast<unsigned long long>(s.steps), s.t_end, s.wall_s, s.eta_abs_max_m, s.roof_force_max_N,
      s.probes_csv.string().c_str());
}

void run_simulate(SimulateArgs& a) {
  if (a.paper_counts) {
    print_paper_counts();
    return;
  }
  auto& c = a.cfg;
  c.tank = Tank::parse(a.tank);
  const auto given = [&](std::string_view f) {
    return std::find(a.given.begin(), a.given.end(), f) != a.given.end();
  };
  std::string set;
  for (const auto& s : solver::apply_formulation(c, given))
    set += fmt::format("{}{} = {}", set.empty() ? "" : ", ", s.field, s.value);
  if (!set.empty() && !c.quiet)
    std::fprintf(stderr, "formulation %s: %s\n", c.formulation.c_str(), set.c_str());
  if (a.count_only) {
    print_estimate(c);
    return;
  }
  if (a.motion.empty())
    throw InputError("--motion: required (a record file, 'none' or 'harmonic:a0=0.02g,f=0.4')");
  std::error_code ec;
  if (fs::equivalent(a.motion, c.out_dir, ec))
    throw InputError(
        fmt::format("--out {}: is the --motion file; give a folder for the run", c.out_dir.string()));
  c.excitation = make_motion(a);
  c.validate();
  if (c.excitation.kind == solver::Excitation::Kind::Record &&
      c.start + c.duration > c.excitation.record.duration() + 1e-9)
    std::fprintf(
        stderr,
        "slosh: WARNING: --start %g s + --duration %g s runs past the end of the motion (%g s long): "
        "the last %g s have no ground motion (free sloshing)\n",
        c.start, c.duration, c.excitation.record.duration(),
        c.start + c.duration - c.excitation.record.duration());
  prepare_out_dir(a);
  double last_print = -1.0;
  solver::ProgressFn progress;
  if (!c.quiet) progress = [&](const solver::Progress& p) { print_progress(p, last_print); };
  solver::RunSummary s;
  {
    InterruptScope on_signal;  // SIGINT / SIGTERM: the solver writes a checkpoint and returns
    s = solver::run_simulation(c, progress, &interrupt_flag());
  }
  if (!c.quiet) std::fprintf(stderr, "\n");
  if (s.while_relaxing) {
    std::fprintf(stderr,
                 "simulate: interrupted while relaxing the initial packing, before t = 0; nothing written, "
                 "run the same command again (without --resume)\n");
    throw CLI::RuntimeError(130);
  }
  print_summary(s);
  if (s.status == solver::RunStatus::Interrupted) {
    std::fprintf(stderr,
                 "simulate: interrupted at t = %.3f s; checkpoint written, continue with the same command "
                 "plus --resume\n",
                 s.t_end);
    std::fflush(stdout);
    throw CLI::RuntimeError(130);
  }
}

}  // namespace

/// One option per field of SimulationConfig's table (config_fields.hpp), in its order: flags for booleans,
/// the tank spec and the motion (with --scale-pga) as text that run_simulate() reads, lists split at ','.
void add_config_options(CLI::App* sub, SimulateArgs& a) {
  for (const auto& f : solver::config_fields()) {
    const std::string opt = f.option(), help(f.help);
    std::visit(
        [&](auto mem) {
          using T = std::remove_reference_t<decltype(a.cfg.*mem)>;
          if constexpr (std::is_same_v<T, bool>) {
            sub->add_flag(opt, a.cfg.*mem, help);
          } else if constexpr (std::is_same_v<T, Tank>) {
            sub->add_option(opt, a.tank, help)->capture_default_str();
          } else if constexpr (std::is_same_v<T, solver::Excitation>) {
            sub->add_option(opt, a.motion, help);
            sub->add_option("--scale-pga", a.scale_pga, "scale the record to this PGA (0.6g, 5.886, 300gal)");
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            sub->add_option(opt, a.cfg.*mem, help)->delimiter(',');
          } else {
            sub->add_option(opt, a.cfg.*mem, help)->capture_default_str();
          }
        },
        f.member);
  }
}

void add_solver_commands(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  auto* sub =
      app.add_subcommand("simulate", "3D/2D WCSPH sloshing simulation of a rigid tank under base motion");
  sub->footer(
      "Examples:\n"
      "  slosh simulate --tank box:L=3,B=3,H=3 --fill 2 --motion ../shared/records/kobe_1995_KJMA_000.AT2 "
      "\\\n"
      "      --scale-pga 0.6g --dx 0.1 --duration 5 --out out/kobe-box\n"
      "  slosh simulate --tank box:L=3,B=3,H=3 --fill 2 --motion none --initial-tilt 0.03 --dim 2 --dx 0.05 "
      "\\\n"
      "      --duration 10 --out out/decay2d\n"
      "  slosh simulate --tank cylinder:R=1.744,H=3 --fill 2 --motion harmonic:a0=0.02g,f=0.4 --out out/h\n"
      "  slosh simulate --paper-counts        (particle counts of the paper's four tanks at dx = 0.05 m)\n"
      "Outputs in DIR: probes.csv (per output interval: wall elevations at 2h and 3h and extrapolated to "
      "the\n"
      "wall, kinetic energy, roof force and base shear sampled and as the peak and impulse over every step;\n"
      "its header names each column with its unit), health.csv, pressure_t*.csv, pressure_series.csv,\n"
      "vtk/*.vtp, run.json, checkpoint.bin. A run killed or interrupted continues with the same command "
      "plus\n"
      "--resume.");
  add_config_options(sub, *args);
  sub->add_flag("--force", args->force, "replace a run already in DIR (its run files are removed first)")
      ->excludes(sub->get_option("--resume"));
  sub->add_flag("--count-only", args->count_only,
                "print particle counts and the memory estimate, do not run");
  sub->add_flag("--paper-counts", args->paper_counts,
                "print the paper's four tanks' particle counts at dx = 0.05 m");
  sub->callback([args, sub] {
    for (const auto& f : solver::config_fields())
      if (sub->get_option(f.option())->count() > 0) args->given.emplace_back(f.name);
    run_simulate(*args);
  });
}

}  // namespace slosh::app
