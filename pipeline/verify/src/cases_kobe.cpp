// SPH against the analytic model on the real Kobe record (KJMA 000), wall elevation 2h inside the +x wall
// against the modal solution (8 modes, zeta 0.5 %) at the probe's position:
// - at low intensity, PGA 0.05 g, where the wave stays linear (peak ~ 0.04 m at the wall of the study's 3 m
//   box at 67 %, against 0.48 m at 0.6 g: docs/solver.md §1): correlation >= 0.9 over 0-10 s (docs/study.md
//   §5), 2D, paper formulation;
// - at the study's 0.6 g on the accurate formulation (docs/solver.md §8), 2D at dx 0.05 m (quick) and the 3D
//   box at dx 0.1 m (full): correlation >= 0.85 over 0-14 s of motion (DualSPHysics with the paper's
//   settings on the same input: 0.49); the paper formulation's 3D run beside it reports its correlation
//   unchecked; its mass and containment rows are checked like every run's.
#include <cmath>

#include <fmt/format.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/units.hpp"
#include "slosh/solver/config_fields.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

using sph::series;

constexpr const char* kRecord = sph::kKobeRecord;

struct KobeSpec {
  std::string tank = "box:L=3,B=3,H=3";  ///< the study's rectangular tank at 67 %
  double fill = 2.0;
  int dim = 2;
  double dx = 0.1;
  double pga_g = 0.05;
  double window = 10.0;  ///< s of motion compared (and simulated)
  double bound = 0.9;    ///< correlation >= bound
  std::string bound_source =
      "docs/analytic.md §4 recipe 3 (Veletsos, 8 modes, zeta 0.5 %); bound docs/study.md §5";
  std::string formulation = "paper";
  bool checked = true;  ///< false: the rows are reported (the paper formulation beside the accurate one)
};

CaseOutput run_kobe(const CaseEnv& env, const std::string& id, const TimeSeries& ag, const KobeSpec& k) {
  const SimRun& r = env.sim(id);
  const auto& c = r.config;
  analytic::ModalOptions mo;
  mo.modes = 8;
  const double px = r.run_json.at("model_tank").at("probe_x_m").get<double>();
  const double D = r.run_json.at("model_tank").at("still_depth_m").get<double>();
  const auto an = analytic::wall_elevation(c.tank, D, ag, mo, px, 0.0);
  std::vector<double> ta(an.size());
  for (std::size_t i = 0; i < ta.size(); ++i) ta[i] = ag.time(i);
  const auto an_p = interp(ta, an, r.probes.t);
  const auto s = slice(r.probes.t, r.probes.eta_pos, 0.0, k.window),
             a = slice(r.probes.t, an_p, 0.0, k.window);
  CaseOutput out;
  const std::string what =
      fmt::format("correlation of eta(+x wall) with the analytic model, 0-{} s", k.window);
  out.rows.push_back(k.checked ? min_row(what, pearson(s, a), k.bound, "", k.bound_source)
                               : info_row(what, pearson(s, a), k.bound, "", k.bound_source + ", reported"));
  out.rows.push_back(info_row(
      fmt::format("peak |eta(+x wall)| SPH, 0-{} s (analytic as reference)", k.window), max_abs(s),
      max_abs(a), "m", "analytic modal solution at the probe x (reported: numerical damping lowers SPH)"));
  sph::mass_rows(r, out.rows, "Kobe");
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title =
      fmt::format("Kobe KJMA 000 scaled to {} g: {}D {}, fill {} m, dx = {} m, {} formulation", k.pga_g,
                  c.dim, c.tank.spec(), c.fill, c.dx, c.formulation);
  p.xlabel = "t (s)", p.ylabel = "eta at +x wall (m)";
  p.series = {series("SPH", r.probes.t, r.probes.eta_pos),
              series("analytic (8 modes, zeta 0.5 %)", r.probes.t, an_p)};
  out.settings = {
      {"record", kRecord}, {"pga_g", k.pga_g}, {"tank", c.tank.spec()},        {"fill_m", c.fill},
      {"dim", c.dim},      {"dx_m", c.dx},     {"formulation", c.formulation}, {"duration_s", c.duration},
      {"probe_x_m", px}};
  return out;
}

Case kobe_case(const std::string& cid, const KobeSpec& k, const std::filesystem::path& shared) {
  auto cfg = sph::config(k.tank, k.fill, k.dim, k.dx, k.window);
  cfg.formulation = k.formulation;
  solver::apply_formulation(cfg, [](std::string_view) { return false; });
  Case c;
  c.id = cid;
  c.group = "kobe";
  c.title = fmt::format("SPH vs analytic on Kobe KJMA 000 at PGA {} g, {}D {}, {} formulation", k.pga_g,
                        k.dim, k.tank, k.formulation);
  c.shared_files = {kRecord};
  c.settings = {{"record", kRecord},
                {"pga_g", k.pga_g},
                {"tank", k.tank},
                {"fill_m", k.fill},
                {"dim", k.dim},
                {"dx_m", k.dx},
                {"formulation", k.formulation}};
  const std::string id = fmt::format("{}-kobe-dx{}", sph::geometry_name(cfg), id_number(k.dx)) +
                         (k.pga_g == 0.05 ? "" : fmt::format("-pga{}", id_number(k.pga_g))) +
                         (k.formulation == "paper" ? "" : "-" + k.formulation);
  const auto ag = sph::kobe_record(shared, k.pga_g).value_or(TimeSeries{});
  if (!ag.values.empty())
    cfg.excitation =
        solver::Excitation::from_record(ag, fmt::format("kobe_1995_KJMA_000.AT2 scaled to {} g", k.pga_g));
  // The 3D runs are long (the accurate one 97 min on two cores at dx 0.1 m, shared with a CI run): all
  // threads, after the rest.
  c.sims = {{id, cfg, k.dim == 3}};
  c.run = [id, ag, k](const CaseEnv& env) { return run_kobe(env, id, ag, k); };
  return c;
}

}  // namespace

std::vector<Case> kobe_cases(Level level, const std::filesystem::path& shared) {
  std::vector<Case> cs;
  KobeSpec low;
  low.dx = level == Level::Quick ? 0.1 : 0.05;
  cs.push_back(kobe_case("kobe.box2d", low, shared));
  KobeSpec strong;
  strong.pga_g = 0.6, strong.window = 14.0, strong.bound = 0.85;
  strong.bound_source =
      "linear modal solution (8 modes, zeta 0.5 %); bound docs/solver.md §8 (DualSPHysics, paper "
      "settings: 0.49)";
  strong.formulation = "accurate";
  // 2D at L/dx = 60 (2400 particles, about 2 min on one core): where liquid pressed against the walls at
  // the contact line crossed the wall surface without the acoustic wall pressure (docs/solver.md §8).
  strong.dx = 0.05;
  cs.push_back(kobe_case("kobe.box2d-0.6g", strong, shared));
  if (level == Level::Quick) return cs;
  strong.dim = 3, strong.dx = 0.1;
  cs.push_back(kobe_case("kobe.box3d-0.6g", strong, shared));
  strong.formulation = "paper", strong.checked = false;
  cs.push_back(kobe_case("kobe.box3d-0.6g-paper", strong, shared));
  return cs;
}

}  // namespace slosh::pipeline::verify
