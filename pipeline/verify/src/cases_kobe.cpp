// SPH against the analytic model on the real Kobe record (KJMA 000) at low intensity: scaled to PGA 0.05 g so
// the wave stays linear (peak ~ 0.04 m at the wall of the study's 3 m box at 67 %, against 0.48 m at 0.6 g:
// docs/solver.md §1). Correlation of the wall elevation >= 0.9 over the first 10 s (docs/study.md §5), the
// analytic model (8 modes, zeta 0.5 %) evaluated at the SPH probe's position.
#include <cmath>

#include <fmt/format.h>

#include "slosh/analytic/modal.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/processing.hpp"
#include "slosh/spectra/record.hpp"
#include "sph_common.hpp"

namespace slosh::pipeline::verify {
namespace {

using sph::series;

constexpr const char* kRecord = "records/kobe_1995_KJMA_000.AT2";
constexpr double kPgaG = 0.05;

CaseOutput run_kobe(const CaseEnv& env, const std::string& id, const TimeSeries& ag) {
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
  const auto s = slice(r.probes.t, r.probes.eta_pos, 0.0, 10.0), a = slice(r.probes.t, an_p, 0.0, 10.0);
  CaseOutput out;
  out.rows.push_back(
      min_row("correlation of eta(+x wall) with the analytic model, 0-10 s", pearson(s, a), 0.9, "",
              "docs/analytic.md §4 recipe 3 (Veletsos, 8 modes, zeta 0.5 %); bound docs/study.md §5"));
  out.rows.push_back(
      info_row("peak |eta(+x wall)| SPH, 0-10 s (analytic as reference)", max_abs(s), max_abs(a), "m",
               "analytic modal solution at the probe x (reported: numerical damping lowers SPH)"));
  sph::mass_rows(r, out.rows, "Kobe");
  auto& p = out.figure.emplace().panels.emplace_back();
  out.figure->title = fmt::format("Kobe KJMA 000 scaled to {} g: {}D {}, fill {} m, dx = {} m", kPgaG, c.dim,
                                  c.tank.spec(), c.fill, c.dx);
  p.xlabel = "t (s)", p.ylabel = "eta at +x wall (m)";
  p.series = {series("SPH", r.probes.t, r.probes.eta_pos),
              series("analytic (8 modes, zeta 0.5 %)", r.probes.t, an_p)};
  out.settings = {{"record", kRecord}, {"pga_g", kPgaG}, {"tank", c.tank.spec()},    {"fill_m", c.fill},
                  {"dim", c.dim},      {"dx_m", c.dx},   {"duration_s", c.duration}, {"probe_x_m", px}};
  return out;
}

Case kobe_case(const std::string& cid, const std::string& tank, double fill, int dim, double dx,
               const std::filesystem::path& shared) {
  auto cfg = sph::config(tank, fill, dim, dx, 10.0);
  Case c;
  c.id = cid;
  c.group = "kobe";
  c.title = fmt::format("SPH vs analytic on Kobe KJMA 000 at PGA {} g, {}D {}", kPgaG, dim, tank);
  c.shared_files = {kRecord};
  c.settings = {{"record", kRecord}, {"pga_g", kPgaG}, {"tank", tank},
                {"fill_m", fill},    {"dim", dim},     {"dx_m", dx}};
  const std::string id = fmt::format("{}-kobe-dx{}", sph::geometry_name(cfg), id_number(dx));
  // The record is read when the catalogue is built only if it exists (else the case is skipped).
  const auto path = shared / kRecord;
  TimeSeries ag;
  if (std::filesystem::exists(path)) {
    ag = spectra::read_record(path).accel;
    spectra::scale_to_pga(ag, kPgaG * kGravity);
    cfg.excitation =
        solver::Excitation::from_record(ag, fmt::format("kobe_1995_KJMA_000.AT2 scaled to {} g", kPgaG));
  }
  c.sims = {{id, cfg}};
  c.run = [id, ag](const CaseEnv& env) { return run_kobe(env, id, ag); };
  return c;
}

}  // namespace

std::vector<Case> kobe_cases(Level level, const std::filesystem::path& shared) {
  // The study's rectangular tank at 67 % (3 m box, fill 2 m), 2D; full adds the finer 2D run.
  std::vector<Case> cs;
  cs.push_back(
      kobe_case("kobe.box2d", "box:L=3,B=3,H=3", 2.0, 2, level == Level::Quick ? 0.1 : 0.05, shared));
  return cs;
}

}  // namespace slosh::pipeline::verify
