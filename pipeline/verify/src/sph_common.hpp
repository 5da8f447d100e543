#pragma once
// Shared pieces of the SPH cases: configurations, the linear first-mode period (own closed form), and the
// rows every run contributes (mass conservation, particles kept).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "internal.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::pipeline::verify::sph {

/// A configuration with the paper's defaults (docs/solver.md §1) and light outputs.
solver::SimulationConfig config(const std::string& tank, double fill, int dim, double dx, double duration);

/// Linear first-mode period of the tank as the particles represent it (box sides nx dx): docs/analytic.md
/// §2.2 w^2 = g k tanh(k D), k = pi/L; §2.3 k = lambda_1/R with lambda_1 from j1p_zero(1).
double linear_period(const solver::SimulationConfig& c);

/// a_g = w(t) a0 sin(2 pi f t) sampled every 1 ms, with the amplitude ramped in as w = (1 - cos)/2 over 1.5
/// forcing periods (from rest the undamped reference keeps a free first-mode vibration that a damped SPH
/// liquid cannot; the ramp keeps it small).
solver::Excitation ramped_harmonic(double a0, double f, double duration);

/// Rows comparing each wall elevation reading of a harmonic run (the lines 2h and 3h inside the walls, the
/// extrapolation to the wall) with the modal solution at its own x: the amplitude at the forcing frequency f
/// after t0 (checked within 3 %, or reported) and the correlation; one figure panel each when `fig` is given.
void probe_reading_rows(const SimRun& r, double t0, double f, bool checked, std::vector<Row>& rows,
                        plot::Figure* fig);

/// An info row of a damped-sinusoid fit's damping ratio against water's 0.5 %, its note the fit's period,
/// standard errors and residual.
Row sinusoid_row(std::string quantity, const analysis::SinusoidFit& f, std::string source);

/// "box2d", "box3d", "cyl3d".
std::string geometry_name(const solver::SimulationConfig& c);

/// A simulation id of the SPH cases: "<geometry>-<kind>-dx<dx>", then the kernel unless the cubic spline and
/// coefh unless 0.92 ("box3d-harmonic-dx0.1-wendland-c2-coefh0.82").
std::string sim_id(const solver::SimulationConfig& c, const std::string& kind);

/// Mass conservation and particles kept inside (docs/solver.md §3 health, §6 test 3).
void mass_rows(const SimRun& run, std::vector<Row>& rows, const std::string& label);

/// The real record of the strong-motion cases (Kobe KJMA 000), relative to the shared folder.
inline constexpr const char* kKobeRecord = "records/kobe_1995_KJMA_000.AT2";

/// That record scaled to `pga_g` (g), or nullopt when the shared folder lacks it (the case is then skipped;
/// the record is read when the catalogue is built only if it exists).
std::optional<TimeSeries> kobe_record(const std::filesystem::path& shared, double pga_g);

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y,
                    std::string style = "lines");

}  // namespace slosh::pipeline::verify::sph
