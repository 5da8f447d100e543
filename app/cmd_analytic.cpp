// Subcommands of slosh::analytic: `periods`, `analytic`, `analytic masses`, `analytic design`.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "slosh/analytic/design.hpp"
#include "slosh/analytic/modal.hpp"
#include "slosh/analytic/models.hpp"
#include "slosh/analytic/report.hpp"
#include "slosh/common/io.hpp"
#include "slosh/spectra/processing.hpp"
#include "slosh/spectra/record.hpp"

namespace slosh::app {
namespace {

namespace an = slosh::analytic;

struct MotionArgs {
  std::string motion, scale_pga, units;
};

struct Motion {
  spectra::Record record;
  double factor = 1.0;
  std::string scale = "none";
};

Motion load_motion(const MotionArgs& a) {
  spectra::ReadOptions ro;
  if (!a.units.empty()) ro.units = parse_accel_unit(a.units);
  Motion m{spectra::read_record(a.motion, ro), 1.0, "none"};
  if (!a.scale_pga.empty()) {
    m.factor = spectra::scale_to_pga(m.record.accel, target_pga(a.scale_pga));
    m.scale = fmt::format("PGA scaled to {} (factor {:.6g})", a.scale_pga, m.factor);
  }
  return m;
}

// ---- periods -------------------------------------------------------------------------------------
struct PeriodsArgs {
  std::string tank, out;
  std::vector<double> fills;  ///< m
  int modes = 3;
  bool json = false;
};

void run_periods(const PeriodsArgs& a) {
  const Tank tank = Tank::parse(a.tank);
  std::string text;
  nlohmann::json j{{"tank", tank.spec()}, {"fills", nlohmann::json::array()}};
  text += fmt::format("# tank: {}; g = {} m/s2; linear potential flow (docs/analytic.md §2)\n", tank.spec(),
                      kGravity);
  text += tank.is_box()
              ? "# box: mode n has k = n pi / L; odd n are excited by motion along x, even n are listed "
                "but not excited\n"
              : "# cylinder: mode n is the n-th zero of J1' (cos(theta) family, all excited by x motion)\n";
  text += "depth_m,fill_ratio,mode,omega_rad_s,period_s\n";
  for (double d : a.fills) {
    const auto modes = an::natural_modes(tank, d, a.modes);
    nlohmann::json f{{"depth_m", d}, {"fill_ratio", d / tank.height}, {"modes", nlohmann::json::array()}};
    for (const auto& m : modes) {
      text += fmt::format("{},{:.6g},{},{:.10g},{:.10g}\n", d, d / tank.height, m.n, m.omega, m.period);
      f["modes"].push_back(an::mode_json(m));
    }
    j["fills"].push_back(f);
  }
  const std::string body = a.json ? j.dump(2) + "\n" : text;
  if (a.out.empty())
    std::cout << body;
  else
    write_text_atomic(a.out, body);
}

// ---- analytic (time history) ---------------------------------------------------------------------
struct HistoryArgs {
  std::string tank, out = ".";
  double fill = 0.0, damping = 0.005;
  int modes = 8;
  MotionArgs motion;
  std::vector<std::vector<double>> eta_at, pressure_at;  // X,Y and X,Y,Z, m
};

// DIR/points.csv: eta at each --eta-at point and impulsive/convective pressure at each --pressure-at point.
void write_points(const HistoryArgs& a, const Tank& tank, const TimeSeries& ag, const an::ModalOptions& opt,
                  const std::filesystem::path& file) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  for (const auto& v : a.eta_at) {
    if (v.size() != 2) throw InputError(fmt::format("--eta-at '{}': expected X,Y in m", fmt::join(v, ",")));
    names.push_back(fmt::format("eta_m@x={};y={}", v[0], v[1]));
    cols.push_back(an::wall_elevation(tank, a.fill, ag, opt, v[0], v[1]));
  }
  for (const auto& v : a.pressure_at) {
    if (v.size() != 3)
      throw InputError(fmt::format("--pressure-at '{}': expected X,Y,Z in m", fmt::join(v, ",")));
    auto p = an::pressure_history(tank, a.fill, ag, opt, v[0], v[1], v[2]);
    names.push_back(fmt::format("p_impulsive_Pa@x={};y={};z={}", v[0], v[1], v[2]));
    cols.push_back(std::move(p.impulsive));
    names.push_back(fmt::format("p_convective_Pa@x={};y={};z={}", v[0], v[1], v[2]));
    cols.push_back(std::move(p.convective));
  }
  std::string s = fmt::format(
      "# slosh analytic points: tank {}, fill {} m; dynamic pressure (hydrostatic excluded), "
      "x from the tank centre, z up from the base\nt_s",
      tank.spec(), a.fill);
  for (const auto& n : names) s += "," + n;
  s += "\n";
  for (std::size_t i = 0; i < ag.size(); ++i) {
    s += fmt::format("{:.6f}", ag.time(i));
    for (const auto& c : cols) s += fmt::format(",{:.9g}", c[i] + 0.0);
    s += "\n";
  }
  write_text_atomic(file, s);
}

std::string history_csv(const an::ModalResponse& r, const HistoryArgs& a, const Tank& tank, const Motion& m) {
  std::string s;
  s += fmt::format("# slosh analytic (Veletsos1984 modal time history, docs/analytic.md §2)\n# tank: {}\n",
                   tank.spec());
  s += fmt::format("# fill_m: {}\n# motion: {} ({}), {}\n# damping: {}\n# modes: {}\n", a.fill,
                   a.motion.motion, spectra::to_string(m.record.format), m.scale, a.damping, a.modes);
  s += fmt::format("# T1_s: {:.6f}\n# truncation_error (1 - sum of wall coefficients): {:.6g}\n",
                   r.modes[0].period, r.truncation_error);
  s += "# units: t s, ag m/s2, eta m (at x = +/- L/2 or R, y = 0), base shear N, moments N m about the base "
       "line "
       "through the centre; sign: Q is the force of the tank on the liquid along +x (Q -> m a_g "
       "quasi-statically)\n";
  s += "t_s,ag_m_s2,eta_pos_m,eta_neg_m,base_shear_N,moment_ebp_Nm,moment_ibp_Nm\n";
  for (std::size_t i = 0; i < r.t.size(); ++i)
    s +=
        fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", r.t[i], r.ag[i], r.eta_pos[i] + 0.0,
                    r.eta_neg[i] + 0.0, r.base_shear[i], r.moment_ebp[i], r.moment_ibp[i]);
  return s;
}

nlohmann::json peak_json(const std::vector<double>& v, const std::vector<double>& t) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i]) > std::abs(v[k])) k = i;
  return {{"max_abs", std::abs(v[k])}, {"value", v[k]}, {"time_s", t[k]}};
}

void run_history(const HistoryArgs& a) {
  const Tank tank = Tank::parse(a.tank);
  tank.validate_fill(a.fill);
  const Motion m = load_motion(a.motion);
  an::ModalOptions opt;
  opt.modes = a.modes;
  opt.damping = a.damping;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = an::modal_time_history(tank, a.fill, m.record.accel, opt);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j{{"model", "Veletsos1984"},
                   {"tank", tank.spec()},
                   {"fill_m", a.fill},
                   {"fill_ratio", a.fill / tank.height},
                   {"motion", a.motion.motion},
                   {"motion_format", spectra::to_string(m.record.format)},
                   {"motion_units", a.motion.units},
                   {"scale_pga", a.motion.scale_pga},
                   {"scale_factor", m.factor},
                   {"dt_s", m.record.accel.dt},
                   {"npts", m.record.accel.size()},
                   {"damping", a.damping},
                   {"modes", a.modes},
                   {"density_kg_m3", opt.density},
                   {"liquid_mass_kg", r.liquid_mass},
                   {"truncation_error", r.truncation_error},
                   {"mass_truncation", r.mass_truncation},
                   {"eta_peak_change_2n_m", r.eta_peak_change_2n},
                   {"compute_ms", ms}};
  j["impulsive"] = {{"mass_ratio", r.impulsive.mass_ratio},
                    {"height_ebp_ratio", r.impulsive.height_ebp_ratio},
                    {"height_ibp_ratio", r.impulsive.height_ibp_ratio}};
  j["periods_s"] = nlohmann::json::array();
  j["convective_modes"] = nlohmann::json::array();
  for (const auto& md : r.modes) {
    j["periods_s"].push_back(md.period);
    j["convective_modes"].push_back(an::mode_json(md));
  }
  j["peaks"] = {{"ag_m_s2", peak_json(r.ag, r.t)},
                {"eta_pos_m", peak_json(r.eta_pos, r.t)},
                {"eta_neg_m", peak_json(r.eta_neg, r.t)},
                {"base_shear_N", peak_json(r.base_shear, r.t)},
                {"moment_ebp_Nm", peak_json(r.moment_ebp, r.t)},
                {"moment_ibp_Nm", peak_json(r.moment_ibp, r.t)}};
  const std::filesystem::path dir(a.out);
  write_text_atomic(dir / "analytic.csv", history_csv(r, a, tank, m));
  if (!a.eta_at.empty() || !a.pressure_at.empty()) {
    write_points(a, tank, m.record.accel, opt, dir / "points.csv");
    j["points_csv"] = (dir / "points.csv").string();
    for (const auto& v : a.eta_at) j["eta_at"].push_back(fmt::format("{}", fmt::join(v, ",")));
    for (const auto& v : a.pressure_at) j["pressure_at"].push_back(fmt::format("{}", fmt::join(v, ",")));
  }
  write_text_atomic(dir / "analytic.json", j.dump(2) + "\n");
  std::printf(
      "T1 = %.4f s; peak eta(+wall) = %.4f m, Q = %.6g N, M_EBP = %.6g N m, M_IBP = %.6g N m (%d modes, "
      "truncation %.3g); computed in %.2f ms\nwrote %s, %s\n",
      r.modes[0].period, j["peaks"]["eta_pos_m"]["max_abs"].get<double>(),
      j["peaks"]["base_shear_N"]["max_abs"].get<double>(),
      j["peaks"]["moment_ebp_Nm"]["max_abs"].get<double>(),
      j["peaks"]["moment_ibp_Nm"]["max_abs"].get<double>(), a.modes, r.truncation_error, ms,
      (dir / "analytic.csv").string().c_str(), (dir / "analytic.json").string().c_str());
}

// ---- analytic masses / design ---------------------------------------------------------------------
struct MassesArgs {
  std::string tank;
  double fill = 0.0;
  int modes = 8;
  bool json = false;
};

void run_masses(const MassesArgs& a) {
  const Tank tank = Tank::parse(a.tank);
  const auto models = an::all_models(tank, a.fill, a.modes);
  if (a.json)
    std::cout << an::models_json(models).dump(2) << "\n";
  else
    std::cout << an::models_text(models, tank, a.fill);
}

struct DesignArgs {
  std::string tank, spectrum;
  double fill = 0.0, damping = 0.005, importance = 1.0;
  int modes = 8;
  bool json = false;
  MotionArgs motion;
};

void run_design(const DesignArgs& a) {
  const Tank tank = Tank::parse(a.tank);
  tank.validate_fill(a.fill);
  if (a.motion.motion.empty() == a.spectrum.empty())
    throw InputError("give exactly one of --motion or --spectrum");
  if (!a.spectrum.empty() && !a.motion.scale_pga.empty())
    throw InputError("--scale-pga applies to --motion only (scale the spectrum when you compute it)");
  std::string origin;
  an::SpectralSource sp = [&] {
    if (!a.spectrum.empty()) return an::SpectralSource::from_csv(a.spectrum, a.damping);
    Motion m = load_motion(a.motion);
    origin = m.scale;
    return an::SpectralSource::from_record(m.record.accel, a.damping, a.motion.motion);
  }();
  an::DesignOptions opt;
  opt.modes = a.modes;
  opt.importance = a.importance;
  const auto r = an::design_values(tank, a.fill, sp, opt);
  if (a.json) {
    auto j = an::design_json(r);
    j["inputs"] = {{"tank", tank.spec()},
                   {"fill_m", a.fill},
                   {"damping", a.damping},
                   {"modes", a.modes},
                   {"importance", a.importance},
                   {"motion", a.motion.motion},
                   {"scale_pga", a.motion.scale_pga},
                   {"scale", origin},
                   {"spectrum", a.spectrum},
                   {"pga_source", sp.pga_source()}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << fmt::format("# spectrum: {} at damping {} ({}); PGA: {}\n", sp.origin(), a.damping,
                             a.spectrum.empty() ? "exact SDOF ordinates" : "log-log interpolation",
                             sp.pga_source())
              << an::design_text(r, tank);
  }
}

void add_motion_options(CLI::App* c, MotionArgs& m, bool required) {
  auto* o =
      c->add_option("--motion", m.motion, "ground-motion record (any format `slosh record info` reads)");
  if (required) o->required();
  c->add_option("--scale-pga", m.scale_pga, "scale the record to this PGA (0.6g, 5.886, 300gal)");
  c->add_option("--units", m.units, "units of the record's values when its header has none (g, m/s2, cm/s2)");
}

}  // namespace

void add_analytic_commands(CLI::App& app) {
  auto pa = std::make_shared<PeriodsArgs>();
  auto* p =
      app.add_subcommand("periods", "natural sloshing periods of a tank at several fill depths (Table 2)");
  p->footer("Example: slosh periods --tank cylinder:R=1.744,H=3 --fills 1.0,2.0,2.55,2.85");
  p->add_option("--tank", pa->tank, "tank spec: box:L=3,B=3,H=3 or cylinder:R=1.744,H=3")->required();
  p->add_option("--fills", pa->fills, "comma list of liquid depths, m")->required()->delimiter(',');
  p->add_option("--modes", pa->modes, "modes per depth (box: n = 1..N incl. unexcited even n)")
      ->capture_default_str();
  p->add_flag("--json", pa->json, "JSON instead of CSV");
  p->add_option("--out", pa->out, "write to FILE (atomically) instead of stdout");
  p->callback([pa] { run_periods(*pa); });

  auto ha = std::make_shared<HistoryArgs>();
  auto ma = std::make_shared<MassesArgs>();
  auto da = std::make_shared<DesignArgs>();
  auto* an_cmd =
      app.add_subcommand("analytic", "Veletsos modal time history: wall elevation, base shear, moment");
  an_cmd->footer(
      "Example: slosh analytic --tank box:L=3,B=3,H=3 --fill 2 --motion kobe.AT2 --scale-pga 0.6g --out "
      "out/\n"
      "Writes DIR/analytic.csv (t_s,ag_m_s2,eta_pos_m,eta_neg_m,base_shear_N,moment_ebp_Nm,moment_ibp_Nm) "
      "and "
      "DIR/analytic.json. Sub-commands: masses, design.");
  an_cmd->require_subcommand(0, 1);
  an_cmd->add_option("--tank", ha->tank, "tank spec: box:L=3,B=3,H=3 or cylinder:R=1.744,H=3");
  an_cmd->add_option("--fill", ha->fill, "liquid depth, m");
  add_motion_options(an_cmd, ha->motion, false);
  an_cmd->add_option("--damping", ha->damping, "modal damping ratio")->capture_default_str();
  an_cmd->add_option("--modes", ha->modes, "number of convective modes")->capture_default_str();
  an_cmd->add_option("--out", ha->out, "output folder")->capture_default_str();
  an_cmd
      ->add_option("--eta-at", ha->eta_at,
                   "also write eta at plan point X,Y (m) to DIR/points.csv (repeatable)")
      ->delimiter(',');
  an_cmd
      ->add_option("--pressure-at", ha->pressure_at,
                   "also write impulsive and convective pressure at X,Y,Z (m) to DIR/points.csv (repeatable)")
      ->delimiter(',');

  auto* ms = an_cmd->add_subcommand("masses",
                                    "impulsive/convective masses and heights: exact series and code models");
  ms->footer("Example: slosh analytic masses --tank cylinder:R=1.744,H=3 --fill 2 --json");
  ms->add_option("--tank", ma->tank, "tank spec")->required();
  ms->add_option("--fill", ma->fill, "liquid depth, m")->required();
  ms->add_option("--modes", ma->modes, "convective modes of the exact series")->capture_default_str();
  ms->add_flag("--json", ma->json, "JSON output");
  ms->callback([ma] { run_masses(*ma); });

  auto* ds = an_cmd->add_subcommand("design",
                                    "design sloshing heights, base shear and moment, freeboard, roof uplift");
  ds->footer(
      "Example: slosh analytic design --tank box:L=3,B=3,H=3 --fill 2.85 --motion kobe.AT2 --scale-pga 0.6g\n"
      "         slosh analytic design --tank cylinder:R=1.744,H=3 --fill 2 --spectrum kobe_spectrum.csv");
  ds->add_option("--tank", da->tank, "tank spec")->required();
  ds->add_option("--fill", da->fill, "liquid depth, m")->required();
  add_motion_options(ds, da->motion, false);
  ds->add_option("--spectrum", da->spectrum,
                 "spectrum CSV written by `slosh spectrum` (log-log interpolation)");
  ds->add_option("--damping", da->damping, "damping of the spectral ordinates")->capture_default_str();
  ds->add_option("--modes", da->modes, "convective modes in the exact SRSS")->capture_default_str();
  ds->add_option("--importance", da->importance, "importance factor I (ACI, API/ASCE)")
      ->capture_default_str();
  ds->add_flag("--json", da->json, "JSON output");
  ds->callback([da] { run_design(*da); });

  an_cmd->callback([ha, ms, ds] {
    if (ms->parsed() || ds->parsed()) return;
    if (ha->tank.empty() || ha->motion.motion.empty() || !(ha->fill > 0.0))
      throw InputError("slosh analytic needs --tank, --fill and --motion (or a sub-command: masses, design)");
    run_history(*ha);
  });
}

}  // namespace slosh::app
