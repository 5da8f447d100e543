#pragma once
// Shared pieces of the SPH cases: configurations, the linear first-mode period (own closed form), and the
// rows every run contributes (mass conservation, particles kept).
#include <string>
#include <vector>

#include "internal.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::pipeline::verify::sph {

/// A configuration with the paper's defaults (solver.md §1) and light outputs.
solver::SimulationConfig config(const std::string& tank, double fill, int dim, double dx, double duration);

/// Linear first-mode period of the tank as the particles represent it (box sides nx dx): analytic.md §2.2
/// w^2 = g k tanh(k D), k = pi/L; §2.3 k = lambda_1/R with lambda_1 from j1p_zero(1).
double linear_period(const solver::SimulationConfig& c);

/// "box2d", "box3d", "cyl3d".
std::string geometry_name(const solver::SimulationConfig& c);

/// Mass conservation and particles kept inside (solver.md §3 health, §6 test 3).
void mass_rows(const SimRun& run, std::vector<Row>& rows, const std::string& label);

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y,
                    std::string style = "lines");

}  // namespace slosh::pipeline::verify::sph
