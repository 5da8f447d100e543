// The solver's probes.csv and health.csv read back by column name (read_csv), and the released-tilt fit.
#include "slosh/pipeline/probes.hpp"

#include <cstdlib>
#include <string>

namespace slosh::pipeline::analysis {

Probes read_probes(const std::filesystem::path& csv) {
  const Csv c = read_csv(csv);
  Probes p;
  // "# probe lines: x = +1.37 m and x = -1.37 m, ..."
  for (const auto& l : c.comments)
    if (const auto k = l.find("probe lines: x = +"); k != std::string::npos)
      p.probe_x = std::strtod(l.c_str() + k + 18, nullptr);
  p.t = c.col("t_s");
  p.ag = c.col("ag_m_s2");
  p.eta_pos = c.col("eta_pos_m");
  p.eta_neg = c.col("eta_neg_m");
  p.ke = c.col("ke_J_per_kg");
  p.roof = c.col("roof_force_N");
  p.shear = c.col("base_shear_N");
  p.moment = c.col("base_moment_Nm");
  p.mass = c.col("mass_kg");
  p.dt = c.col("dt_s");
  p.eta_pos_outer = c.col("eta_pos_outer_m");
  p.eta_neg_outer = c.col("eta_neg_outer_m");
  p.eta_wall_pos = c.col("eta_wall_pos_m");
  p.eta_wall_neg = c.col("eta_wall_neg_m");
  p.roof_peak = c.col("roof_force_peak_N");
  p.roof_impulse = c.col("roof_impulse_Ns");
  p.shear_peak = c.col("base_shear_peak_N");
  p.shear_impulse = c.col("base_shear_impulse_Ns");
  return p;
}

Health read_health(const std::filesystem::path& csv) {
  const Csv c = read_csv(csv);
  Health h;
  h.t = c.col("t_s");
  h.outside = c.col("outside");
  h.max_speed = c.col("max_speed_m_s");
  h.rho_min = c.col("rho_min_kg_m3");
  h.rho_max = c.col("rho_max_kg_m3");
  h.max_disp = c.col("max_disp_m");
  h.bottom_force = c.col("bottom_force_N");
  return h;
}

std::vector<double> antisymmetric(const Probes& p) {
  std::vector<double> s(p.t.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.5 * (p.eta_pos[i] - p.eta_neg[i]);
  return s;
}

DecayWindow decay_window(const Probes& p, double t0) {
  DecayWindow w;
  const auto a = antisymmetric(p);
  // A column the caller did not read (the study reads only the elevations) stays empty.
  auto take = [&](const std::vector<double>& col, std::vector<double>& out, std::size_t i) {
    if (col.size() == p.t.size()) out.push_back(col[i]);
  };
  for (std::size_t i = 0; i < p.t.size(); ++i)
    if (p.t[i] >= t0)
      w.t.push_back(p.t[i]), take(p.shear, w.shear, i), take(a, w.eta, i), take(p.ke, w.ke, i);
  return w;
}

DecayFit fit_released_tilt(const Probes& p, double T1, double hysteresis) {
  const auto w = decay_window(p, 0.5 * T1);
  return fit_free_decay(w.t, w.eta, hysteresis);
}

DampingEstimates estimate_damping(const Probes& p, double t0, double period, double damping) {
  const auto w = decay_window(p, t0);
  return {fit_damped_sinusoid(w.t, w.shear, period, damping),
          fit_damped_sinusoid(w.t, w.eta, period, damping), fit_energy_decay(w.t, w.ke, period)};
}

}  // namespace slosh::pipeline::analysis
