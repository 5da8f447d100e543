// bench/sph: SPH solver speed (BENCHMARKS.md). Prints one `key: value` per line.
// Default case: the DualSPHysics comparison of BENCHMARKS.md (box 3.5 x 2.5 x 3 m, 2.0 m water, dx = 0.05 m,
// the paper's settings). `--tank box:L=3,B=3,H=3` gives the study's rectangular 67 % tank. `--formulation
// accurate` times that formulation and then the paper's on the same case, and prints their ratios (cost per
// step, time to solution). Usage: sph [--tank SPEC] [--fill D] [--dx S] [--steps N] [--threads N] [--dim 2|3]
// [--kernel K] [--formulation paper|accurate] [--integrator NAME]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "slosh/solver/bench.hpp"
#include "slosh/solver/config_fields.hpp"

int main(int argc, char** argv) {
  slosh::solver::SimulationConfig c;
  c.tank = slosh::Tank::parse("box:L=3.5,B=2.5,H=3");
  c.fill = 2.0;
  c.dx = 0.05;
  int steps = 20;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw slosh::InputError(a + ": missing value");
        return argv[++i];
      };
      if (a == "--tank")
        c.tank = slosh::Tank::parse(next());
      else if (a == "--fill")
        c.fill = std::atof(next().c_str());
      else if (a == "--dx")
        c.dx = std::atof(next().c_str());
      else if (a == "--steps")
        steps = std::atoi(next().c_str());
      else if (a == "--threads")
        c.threads = std::atoi(next().c_str());
      else if (a == "--dim")
        c.dim = std::atoi(next().c_str());
      else if (a == "--kernel")
        c.kernel = next();
      else if (a == "--formulation")
        c.formulation = next();
      else if (a == "--integrator")
        c.integrator = next();
      else if (a == "--help" || a == "-h") {
        std::printf(
            "usage: sph [--tank box:L=3.5,B=2.5,H=3] [--fill 2] [--dx 0.05] [--steps 20] [--threads 0]\n"
            "           [--dim 3] [--kernel cubic-spline] [--formulation paper|accurate]\n"
            "           [--integrator predictor-corrector|symplectic|verlet]\n"
            "example: sph --tank box:L=3,B=3,H=3 --dx 0.05 --steps 20 --threads 2\n");
        return 0;
      } else
        throw slosh::InputError("unknown option " + a);
    }
    const bool kernel_given = c.kernel != slosh::solver::SimulationConfig{}.kernel;
    const auto paper = c;
    slosh::solver::apply_formulation(c, [&](std::string_view f) { return f == "kernel" && kernel_given; });
    const auto r = slosh::solver::run_benchmark(c, steps);
    const double sps = r.steps / r.wall_s;
    const double pairs_s = r.pairs_per_evaluation * r.evaluations_per_step * sps;
    const double mean_dt = r.simulated_s / r.steps;
    std::printf("case: %s fill %.3g m dx %.3g m dim %d kernel %s formulation %s\n", c.tank.spec().c_str(),
                c.fill, c.dx, c.dim, c.kernel.c_str(), c.formulation.c_str());
    std::printf("particles: %zu\nliquid_particles: %zu\nboundary_particles: %zu\n", r.particles.total(),
                r.particles.fluid, r.particles.boundary);
    std::printf("compaction: %s\n", r.compaction);
    std::printf("threads: %d\nsteps: %d\nwall_s: %.3f\nsteps_per_s: %.3f\n", r.threads, r.steps, r.wall_s,
                sps);
    std::printf("particle_steps_per_s: %.4g\n", sps * static_cast<double>(r.particles.total()));
    std::printf("pair_interactions_per_eval: %.4g\nevaluations_per_step: %d\n", r.pairs_per_evaluation,
                r.evaluations_per_step);
    std::printf("pairs_per_particle: %.1f\n", r.pairs_per_evaluation / r.particles.total());
    std::printf("pair_interactions_per_s: %.4g\nns_per_interaction: %.3f\n", pairs_s, 1e9 / pairs_s);
    std::printf("bytes_per_particle: %.1f\nmean_dt_s: %.4e\n", r.bytes_per_particle, mean_dt);
    // Projected wall time of one paper case: 20 s of motion at the measured steps/s and mean time step.
    std::printf("projected_case_hours: %.2f\n", 20.0 / mean_dt / sps / 3600.0);
    if (r.relaxed)  // before the steps; a study relaxes once per tank and fill, for all its motions
      std::printf("relaxation_s: %.3f\nrelaxation_iterations: %d\nrelaxation_converged: %d\n", r.relax_s,
                  r.relax_iterations, r.relax_converged ? 1 : 0);
    if (c.formulation != "paper") {
      auto pc = paper;
      pc.formulation = "paper";
      pc.integrator = slosh::solver::SimulationConfig{}.integrator;  // the paper's
      const auto rp = slosh::solver::run_benchmark(pc, steps);
      const double cost = r.wall_s / r.steps, cost_p = rp.wall_s / rp.steps;
      const double dt_p = rp.simulated_s / rp.steps;
      std::printf("paper_wall_s: %.3f\npaper_mean_dt_s: %.4e\n", rp.wall_s, dt_p);
      std::printf("cost_per_step_vs_paper: %.3f\n", cost / cost_p);
      std::printf("time_to_solution_vs_paper: %.3f\n", (cost / mean_dt) / (cost_p / dt_p));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sph: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
