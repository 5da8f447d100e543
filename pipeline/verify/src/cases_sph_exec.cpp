// SPH execution cases (docs/solver.md §6 test 6): the same probes for 1 and 2 threads, and a
// checkpoint-resume run equal to the uninterrupted one. Both compare probes.csv byte for byte (and every
// probe value bitwise).
#include <atomic>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "slosh/common/io.hpp"
#include "slosh/common/units.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

using sph::config;
using sph::series;

/// A short forced 2D run: every term of the formulation is active (waves, Shepard filter every 30 steps).
solver::SimulationConfig exec_config(double dx) {
  auto cfg = config("box:L=3,B=3,H=1.2", 0.9, 2, dx, 0.6);
  cfg.excitation = solver::Excitation::harmonic(0.05 * kGravity, 0.5);
  cfg.excitation.label = "harmonic:a0=0.05g,f=0.5";
  cfg.initial_tilt = 0.03;
  return cfg;
}

std::vector<std::string> data_lines(const std::filesystem::path& p) {
  std::vector<std::string> out;
  for (auto& l : read_lines(p))
    if (!l.empty() && l[0] != '#') out.push_back(std::move(l));
  return out;
}

/// Rows differing between two probe files, and the largest |difference| of any value.
std::pair<double, double> compare(const std::filesystem::path& a, const std::filesystem::path& b) {
  const auto la = data_lines(a), lb = data_lines(b);
  double differ = static_cast<double>(la.size() > lb.size() ? la.size() - lb.size() : lb.size() - la.size());
  for (std::size_t i = 0; i < std::min(la.size(), lb.size()); ++i)
    if (la[i] != lb[i]) differ += 1;
  const Probes pa = read_probes(a), pb = read_probes(b);
  double dmax = pa.t.size() == pb.t.size() ? 0.0 : kNaN;
  for (std::size_t i = 0; i < std::min(pa.t.size(), pb.t.size()); ++i)
    for (auto [x, y] : {std::pair{pa.eta_pos[i], pb.eta_pos[i]},
                        {pa.ke[i], pb.ke[i]},
                        {pa.shear[i], pb.shear[i]},
                        {pa.moment[i], pb.moment[i]},
                        {pa.mass[i], pb.mass[i]},
                        {pa.dt[i], pb.dt[i]}})
      dmax = std::max(dmax, std::abs(x - y));
  return {differ, dmax};
}

solver::RunSummary run_in(solver::SimulationConfig cfg, const std::filesystem::path& dir, int threads) {
  cfg.out_dir = dir;
  cfg.threads = threads;
  return solver::run_simulation(cfg);
}

CaseOutput run_threads(const CaseEnv& env) {
  const auto cfg = exec_config(0.1);
  run_in(cfg, env.work_dir / "t1", 1);
  run_in(cfg, env.work_dir / "t2", 2);
  const auto [differ, dmax] = compare(env.work_dir / "t1/probes.csv", env.work_dir / "t2/probes.csv");
  CaseOutput out;
  Row r = abs_row("probes.csv rows differing, 1 vs 2 threads", differ, 0.0, 0.0, "rows",
                  "docs/solver.md §5/§6 test 6 (results independent of the thread count, bitwise)");
  if (env.threads < 2) r.note = "run with --threads 1: the 2-thread run was limited to one thread";
  out.rows.push_back(r);
  out.rows.push_back(abs_row("max |difference| of any probe value, 1 vs 2 threads", dmax, 0.0, 0.0, "",
                             "docs/solver.md §6 test 6 (bitwise equality)"));
  const Probes p1 = read_probes(env.work_dir / "t1/probes.csv"),
               p2 = read_probes(env.work_dir / "t2/probes.csv");
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title = "1 vs 2 threads: eta at the +x wall";
  p.xlabel = "t (s)", p.ylabel = "eta (m)";
  p.series = {series("1 thread", p1.t, p1.eta_pos), series("2 threads", p2.t, p2.eta_pos, "points")};
  out.settings = {{"config", sim_config_json(cfg)}};
  return out;
}

CaseOutput run_resume(const CaseEnv& env) {
  const auto cfg = exec_config(0.1);
  const int threads = std::max(1, env.threads);
  run_in(cfg, env.work_dir / "full", threads);
  // Interrupted at about half time (the cancel flag, as a SIGINT would set it), then resumed.
  std::atomic<bool> stop{false};
  auto part = cfg;
  part.out_dir = env.work_dir / "resumed";
  part.threads = threads;
  const auto s1 = solver::run_simulation(
      part,
      [&](const solver::Progress& p) {
        if (p.t >= 0.5 * cfg.duration) stop = true;
      },
      &stop);
  part.resume = true;
  const auto s2 = solver::run_simulation(part);
  CaseOutput out;
  out.rows.push_back(max_row("first part stopped at t (must be before the end)", s1.t_end, 0.9 * cfg.duration,
                             "s", "test precondition: the run was really interrupted"));
  out.rows.push_back(
      abs_row("resumed run completed to t", s2.t_end, cfg.duration, 1e-9, "s", "configured duration"));
  const auto [differ, dmax] = compare(env.work_dir / "full/probes.csv", env.work_dir / "resumed/probes.csv");
  out.rows.push_back(abs_row("probes.csv rows differing, resumed vs uninterrupted", differ, 0.0, 0.0, "rows",
                             "docs/solver.md §4 / §6 test 6 (resume gives the same probes)"));
  out.rows.push_back(abs_row("max |difference| of any probe value, resumed vs uninterrupted", dmax, 0.0, 0.0,
                             "", "docs/solver.md §6 test 6 (bitwise equality)"));
  const Probes a = read_probes(env.work_dir / "full/probes.csv"),
               b = read_probes(env.work_dir / "resumed/probes.csv");
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title = fmt::format("Checkpoint-resume: interrupted at t = {:.3f} s", s1.t_end);
  p.xlabel = "t (s)", p.ylabel = "eta at +x wall (m)";
  p.series = {series("uninterrupted", a.t, a.eta_pos),
              series("interrupted + resumed", b.t, b.eta_pos, "points")};
  out.settings = {{"config", sim_config_json(cfg)}, {"interrupted_at_s", s1.t_end}};
  return out;
}

}  // namespace

std::vector<Case> sph_exec_cases(Level) {
  Case t;
  t.id = "sph.box2d.threads";
  t.group = "sph";
  t.title = "Same probes for 1 and 2 threads (2D, forced, dx = 0.1 m, 0.6 s)";
  t.heavy = true;
  t.exclusive = true;
  t.run = run_threads;
  Case r;
  r.id = "sph.box2d.resume";
  r.group = "sph";
  r.title = "Checkpoint-resume equals the uninterrupted run (2D, forced, dx = 0.1 m, 0.6 s)";
  r.heavy = true;
  r.run = run_resume;
  return {t, r};
}

}  // namespace slosh::pipeline::verify
