// Shared pieces of the SPH cases (sph_common.hpp).
#include "sph_common.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "slosh/common/units.hpp"
#include "slosh/spectra/processing.hpp"
#include "slosh/spectra/record.hpp"

namespace slosh::pipeline::verify::sph {

solver::SimulationConfig config(const std::string& tank, double fill, int dim, double dx, double duration) {
  solver::SimulationConfig c;
  c.tank = Tank::parse(tank);
  c.fill = fill;
  c.dim = dim;
  c.dx = dx;
  c.duration = duration;
  c.output_dt = 0.01;
  c.pressure_series_dt = 0.0;  // the low-rate pressure series is not used here
  c.checkpoint_minutes = 0.0;  // only the final checkpoint
  c.quiet = true;
  return c;
}

double linear_period(const solver::SimulationConfig& c) {
  const double depth = c.fill;  // the solver places the requested depth exactly (geometry.hpp, TankModel)
  double k = 0;
  if (c.tank.is_box())
    k = kPi / (std::lround(c.tank.length / c.dx) * c.dx);
  else
    k = j1p_zero(1) / c.tank.radius;
  return 2 * kPi / std::sqrt(kGravity * k * std::tanh(k * depth));
}

std::string geometry_name(const solver::SimulationConfig& c) {
  if (c.dim == 2) return "box2d";
  return c.tank.is_box() ? "box3d" : "cyl3d";
}

std::string sim_id(const solver::SimulationConfig& c, const std::string& kind) {
  const std::string kernel = c.kernel == "cubic-spline" ? "" : "-" + c.kernel;
  const std::string coefh = c.coefh == 0.92 ? "" : "-coefh" + id_number(c.coefh);
  return fmt::format("{}-{}-dx{}{}{}", geometry_name(c), kind, id_number(c.dx), kernel, coefh);
}

void mass_rows(const SimRun& run, std::vector<Row>& rows, const std::string& label) {
  const auto& m = run.probes.mass;
  double drift = 0;
  for (double v : m) drift = std::max(drift, std::abs(v - m.front()));
  rows.push_back(max_row(label + ": liquid mass drift max |m(t) - m(0)| / m(0)",
                         m.empty() ? kNaN : drift / m.front(), 1e-12, "",
                         "docs/solver.md §6 test 3 (mass exact: fixed particle masses, none may leave)"));
  double outside = 0;
  for (double v : run.health.outside) outside = std::max(outside, v);
  rows.push_back(abs_row(label + ": particles outside the tank (max over the run)",
                         run.health.outside.empty() ? kNaN : outside, 0.0, 0.0, "",
                         "docs/solver.md §6 test 3 (none leaves)"));
}

std::optional<TimeSeries> kobe_record(const std::filesystem::path& shared, double pga_g) {
  const auto path = shared / kKobeRecord;
  if (!std::filesystem::exists(path)) return std::nullopt;
  auto ag = spectra::read_record(path).accel;
  spectra::scale_to_pga(ag, pga_g * kGravity);
  return ag;
}

plot::Series series(std::string label, std::vector<double> x, std::vector<double> y, std::string style) {
  return plot::Series{std::move(label), std::move(x), std::move(y), std::move(style)};
}

solver::Excitation ramped_harmonic(double a0, double f, double duration) {
  const double ramp = 1.5 / f;
  TimeSeries ag;
  ag.dt = 0.001;
  for (double t = 0; t <= duration + 0.5 + 1e-12; t += ag.dt) {
    const double w = t < ramp ? 0.5 * (1 - std::cos(kPi * t / ramp)) : 1.0;
    ag.values.push_back(w * a0 * std::sin(2 * kPi * f * t));
  }
  return solver::Excitation::from_record(
      ag, fmt::format("harmonic:a0={:.4g}g,f={:.4f} ramped over {:.2f} s", a0 / kGravity, f, ramp));
}

Row sinusoid_row(std::string quantity, const analysis::SinusoidFit& f, std::string source) {
  Row r = info_row(std::move(quantity), f.damping, 0.005, "", std::move(source));
  r.note = fmt::format("{}: period {:.4f} +- {:.4f} s, zeta +- {:.4f}, rms residual {:.1f} % of max",
                       f.converged ? "converged" : "NOT converged", f.period, f.period_se, f.damping_se,
                       100 * f.rms_residual);
  return r;
}

}  // namespace slosh::pipeline::verify::sph
