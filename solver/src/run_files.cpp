// Output schedule and run directory of one simulation.
#include "run_files.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "output.hpp"
#include "probes.hpp"
#include "slosh/common/io.hpp"

namespace slosh::solver::detail {

namespace fs = std::filesystem;

RunFiles::RunFiles(const SimulationConfig& cfg, const TankModel& model) : cfg_(cfg), model_(model) {
  dir = cfg.out_dir;
  probes = dir / "probes.csv";
  health = dir / "health.csv";
  series = dir / "pressure_series.csv";
  checkpoint = dir / "checkpoint.bin";
  run_json = dir / "run.json";
  vtk_dir = dir / "vtk";
  ptimes_ = cfg.pressure_times;
  std::sort(ptimes_.begin(), ptimes_.end());
  ptimes_.erase(std::unique(ptimes_.begin(), ptimes_.end()), ptimes_.end());
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message()));
}

void RunFiles::start() {
  // Here, not when constructed: a run interrupted while it relaxes leaves no run file (`slosh simulate`
  // counts vtk/ among them).
  std::error_code ec;
  if (cfg_.vtk_dt > 0.0) fs::create_directories(vtk_dir, ec);
  auto open = [&](std::ofstream& o, const fs::path& p, const std::string& header) {
    o.open(p, std::ios::trunc);
    if (!o) throw IoError(fmt::format("{}: cannot open for writing", p.string()));
    o << header;
  };
  open(probes_out_, probes, probes_header(cfg_, model_));
  open(health_out_, health, health_header(cfg_));
  if (cfg_.pressure_series_dt > 0.0) open(series_out_, series, series_header(cfg_, model_));
}

void RunFiles::reopen(const Bookkeeping& bk) {
  auto open = [&](std::ofstream& o, const fs::path& p, std::uint64_t bytes) {
    std::error_code ec;
    if (!fs::exists(p) || fs::file_size(p, ec) < bytes)
      throw InputError(where(p.string(), 0, "--resume: this file is shorter than at the checkpoint"));
    fs::resize_file(p, bytes, ec);
    if (ec) throw IoError(fmt::format("{}: cannot truncate to the checkpoint: {}", p.string(), ec.message()));
    o.open(p, std::ios::app);
    if (!o) throw IoError(fmt::format("{}: cannot open for appending", p.string()));
  };
  open(probes_out_, probes, bk.probes_bytes);
  open(health_out_, health, bk.health_bytes);
  if (cfg_.pressure_series_dt > 0.0) open(series_out_, series, bk.series_bytes);
  std::error_code ec;
  if (cfg_.vtk_dt > 0.0) fs::create_directories(vtk_dir, ec);  // a resume may add snapshots
}

bool RunFiles::probe_due_by(const Bookkeeping& bk, double t) const {
  return due(t, static_cast<double>(bk.next_out) * cfg_.output_dt);
}

fs::path RunFiles::profile_path(double t) const { return dir / fmt::format("pressure_t{:.3f}.csv", t); }
fs::path RunFiles::vtk_path(std::uint64_t k) const {
  return vtk_dir / fmt::format("particles_{:05d}.vtp", k);
}

namespace {
/// a + w (b - a) for every measured column (equal values stay exact: the mass, the dt of one step).
ProbeRow lerp(const ProbeRow& a, const ProbeRow& b, double w) {
  auto l = [w](double x, double y) { return x + w * (y - x); };
  ProbeRow r = b;
  for (auto m : {&ProbeRow::eta_pos, &ProbeRow::eta_neg, &ProbeRow::ke, &ProbeRow::roof, &ProbeRow::shear,
                 &ProbeRow::moment, &ProbeRow::mass, &ProbeRow::eta_pos_outer, &ProbeRow::eta_neg_outer,
                 &ProbeRow::eta_wall_pos, &ProbeRow::eta_wall_neg})
    r.*m = l(a.*m, b.*m);
  return r;
}
}  // namespace

// Every row due by sim.t. The force windows hold the steps since the last row; the last step [t - h, t]
// straddles a row time t_k < t, so its share after t_k, F (t - t_k), moves to the next window (its force
// counts in both windows' peaks).
template <int D>
void RunFiles::write_probe_rows(Sim<D>& sim, Bookkeeping& bk, const std::function<double(double)>& ag,
                                const ProbeRow* before, const ProbeRow& after, const HealthRow& hr) {
  const double t = sim.t;
  bool health_written = false;
  for (double tk; due(t, tk = static_cast<double>(bk.next_out) * cfg_.output_dt); ++bk.next_out) {
    const bool inside = before && tk < t && t > before->t;
    ProbeRow row = inside ? lerp(*before, after, (tk - before->t) / (t - before->t)) : after;
    if (inside) row.t = tk, row.ag = ag(tk);
    const double tail = inside ? t - tk : 0.0;
    ForceWindow roof = sim.roof_window, shear = sim.shear_window;
    roof.impulse -= sim.last.roof_fz * tail, shear.impulse -= sim.last.wall_fx * tail;
    roof.add_sample(row.roof), shear.add_sample(row.shear);
    row.roof_peak = roof.hi, row.roof_impulse = roof.impulse;
    row.shear_peak = shear.peak_abs(), row.shear_impulse = shear.impulse;
    probes_out_ << probe_line(row);
    if (!health_written) health_out_ << health_line(t, hr), health_written = true;  // at the step's end
    sim.roof_window = ForceWindow{}, sim.shear_window = ForceWindow{};
    if (tail > 0.0)
      sim.roof_window.add_step(sim.last.roof_fz, tail), sim.shear_window.add_step(sim.last.wall_fx, tail);
  }
}

template <int D>
void RunFiles::write_due(Sim<D>& sim, Bookkeeping& bk, const std::function<double(double)>& ag,
                         const ProbeRow* before) {
  const double t = sim.t;
  const bool out = probe_due_by(bk, t);
  auto vtk_at = [&] { return static_cast<double>(bk.next_vtk) * cfg_.vtk_dt; };
  auto ser_at = [&] { return static_cast<double>(bk.next_series) * cfg_.pressure_series_dt; };
  const bool vtk = cfg_.vtk_dt > 0.0 && due(t, vtk_at());
  const bool ser = cfg_.pressure_series_dt > 0.0 && due(t, ser_at());
  const bool prof = bk.next_pressure < ptimes_.size() && due(t, ptimes_[bk.next_pressure]);
  if (!out && !vtk && !ser && !prof) return;
  HealthRow hr;
  const ProbeRow row = measure<D>(sim, ag(t), hr);  // also brings the EOS and grid up to date
  if (out) write_probe_rows(sim, bk, ag, before, row, hr);
  if (ser || prof) {
    const Profile p = wall_pressure<D>(sim);
    if (ser) series_out_ << series_line(t, p);
    while (cfg_.pressure_series_dt > 0.0 && due(t, ser_at())) ++bk.next_series;
    for (; bk.next_pressure < ptimes_.size() && due(t, ptimes_[bk.next_pressure]); ++bk.next_pressure)
      write_profile(profile_path(ptimes_[bk.next_pressure]), t, cfg_, model_, p);
  }
  if (vtk) {
    write_vtp(vtk_path(bk.next_vtk), snapshot<D>(sim));
    ++bk.next_vtk;
    std::vector<std::pair<double, std::string>> list;
    for (std::uint64_t k = 0; k < bk.next_vtk; ++k)
      list.emplace_back(static_cast<double>(k) * cfg_.vtk_dt, vtk_path(k).filename().string());
    write_pvd(vtk_dir / "particles.pvd", list);
  }
}

void RunFiles::flush(Bookkeeping& bk) {
  auto fl = [](std::ofstream& o, std::uint64_t& bytes, const fs::path& p) {
    if (!o.is_open()) return;
    o.flush();
    if (!o) throw IoError(fmt::format("{}: write failed", p.string()));
    bytes = static_cast<std::uint64_t>(o.tellp());
  };
  fl(probes_out_, bk.probes_bytes, probes);
  fl(health_out_, bk.health_bytes, health);
  fl(series_out_, bk.series_bytes, series);
}

void RunFiles::summarise(RunSummary& s) const {
  s.probes_csv = probes, s.run_json = run_json, s.checkpoint = checkpoint, s.health_csv = health;
  s.pressure_series_csv = cfg_.pressure_series_dt > 0.0 ? series : fs::path{};
  s.vtk_dir = cfg_.vtk_dt > 0.0 ? vtk_dir : fs::path{};
  for (double t : ptimes_)
    if (fs::exists(profile_path(t))) s.pressure_profiles.push_back(profile_path(t));
  // Peaks over the whole probes file (including the part before a resume).
  s.dt_min_s = std::numeric_limits<double>::max();
  for (const auto& line : read_lines(probes)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::strtod(item.c_str(), nullptr));
    if (v.size() < kProbeColumns) continue;
    s.eta_max_m = std::max({s.eta_max_m, v[2], v[3]});
    s.eta_abs_max_m = std::max({s.eta_abs_max_m, std::abs(v[2]), std::abs(v[3])});
    s.eta_wall_max_m = std::max({s.eta_wall_max_m, v[12], v[13]});
    s.ke_max_J_per_kg = std::max(s.ke_max_J_per_kg, v[4]);
    s.roof_force_max_N = std::max(s.roof_force_max_N, v[14]);
    s.base_shear_abs_max_N = std::max(s.base_shear_abs_max_N, std::abs(v[6]));
    s.base_moment_abs_max_Nm = std::max(s.base_moment_abs_max_Nm, std::abs(v[7]));
    s.dt_min_s = std::min(s.dt_min_s, v[9]);
  }
}

template <int D>
void RunFiles::write_run_json(const Sim<D>& sim, const RunSummary& s, const std::string& status, double wall,
                              const std::string& message) const {
  nlohmann::json j;
  j["version"] = SLOSH_VERSION;
  j["status"] = status;
  if (!message.empty()) j["message"] = message;
  j["config"] = cfg_.to_json();
  j["particles"] = {{"liquid", sim.f.n}, {"boundary", sim.bd.n}, {"total", sim.f.n + sim.bd.n}};
  const double volume = static_cast<double>(sim.f.n) * model_.particle_volume();
  j["model_tank"] = {{"half_length_x_m", model_.half_x}, {"half_width_y_m", model_.half_y},
                     {"radius_m", model_.radius},        {"roof_m", model_.height},
                     {"still_depth_m", model_.depth},    {"freeboard_m", model_.height - model_.depth},
                     {"liquid_volume_m3", volume},       {"liquid_layers", model_.nz_fluid},
                     {"layer_dz_m", model_.dz},          {"air_layer_dz_m", model_.dz_air},
                     {"probe_x_m", model_.probe_x},      {"probe_x_outer_m", model_.probe_x_outer},
                     {"pressure_x_m", model_.pressure_x}};
  if (cfg_.dim == 2) j["model_tank"]["liquid_volume_note"] = "m^2 per metre of width (2D)";
  j["particle_mass_kg"] = sim.p.mass;
  j["boundary_particle_mass_kg"] = sim.p.mass_b;
  j["steps"] = sim.step;
  j["t_end_s"] = sim.t;
  j["wall_s_this_process"] = wall;
  j["resumed"] = s.resumed;
  j["memory_bytes"] = sim.memory_bytes();
  j["thermal_energy_J"] = sim.thermal;
  const Relaxation& rx = sim.relaxation;
  j["packing"] = {{"relaxed", rx.applied}};
  if (rx.applied)
    j["packing"].update({{"iterations", rx.iterations},
                         {"residual_m_s2", rx.residual},
                         {"converged", rx.converged},
                         {"read_from_state_file", rx.read},
                         {"tolerance_m_s2", kRelaxTolerance * sim.p.g}});
  j["peaks"] = {{"eta_max_m", s.eta_max_m},
                {"eta_abs_max_m", s.eta_abs_max_m},
                {"eta_wall_max_m", s.eta_wall_max_m},
                {"roof_force_max_N", s.roof_force_max_N},
                {"base_shear_abs_max_N", s.base_shear_abs_max_N},
                {"base_moment_abs_max_Nm", s.base_moment_abs_max_Nm},
                {"ke_max_J_per_kg", s.ke_max_J_per_kg},
                {"dt_min_s", s.dt_min_s}};
  j["files"] = {{"probes", probes.filename().string()},
                {"health", health.filename().string()},
                {"checkpoint", checkpoint.filename().string()}};
  write_text_atomic(run_json, j.dump(2) + "\n");
}

template void RunFiles::write_due<2>(Sim<2>&, Bookkeeping&, const std::function<double(double)>&,
                                     const ProbeRow*);
template void RunFiles::write_due<3>(Sim<3>&, Bookkeeping&, const std::function<double(double)>&,
                                     const ProbeRow*);
template void RunFiles::write_run_json<2>(const Sim<2>&, const RunSummary&, const std::string&, double,
                                          const std::string&) const;
template void RunFiles::write_run_json<3>(const Sim<3>&, const RunSummary&, const std::string&, double,
                                          const std::string&) const;

}  // namespace slosh::solver::detail
