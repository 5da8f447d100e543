// Stages plot/*: a gnuplot PNG for every figure of docs/study.md section 2 (Fig. 10 is the VTK output).
// Plots run after failures: a failed case leaves an empty panel whose title says so.
#include <cmath>

#include <fmt/format.h>

#include "slosh/common/gnuplot.hpp"
#include "slosh/common/units.hpp"
#include "stages.hpp"

namespace slosh::pipeline::detail {

namespace {

using plot::Figure;
using plot::Panel;
using plot::Series;

std::vector<double> scaled(std::vector<double> v, double f) {
  for (auto& x : v) x *= f;
  return v;
}

/// The CSV behind task `id`'s file `rel`, or nullopt (with a reason) if the task did not succeed.
std::optional<Csv> data_of(const Context& c, const std::string& id, const std::string& rel,
                           std::string& why) {
  if (!succeeded(c.dep_status(id))) {
    why = to_string(c.dep_status(id));
    return std::nullopt;
  }
  return read_csv(c.out_dir() / rel);
}

json save(Context& c, const Figure& f, const std::string& name, const std::string& caption) {
  const std::string rel = "plots/" + name + ".png";
  plot::write_png(f, c.path(rel));
  return {{"files", {rel}}, {"caption", caption}};
}

json fig3(Context& c, const Study& st) {
  Figure f;
  f.title = fmt::format("Fig. 3 - ground accelerations scaled to PGA {}", st.processing.scale_pga);
  f.height_per_panel = 260;
  for (const auto& m : st.motions) {
    auto& p = f.panels.emplace_back();
    p.xlabel = "t (s)";
    p.ylabel = "a_g (g)";
    std::string why;
    const std::string id = "motion/" + m.name;
    auto d = data_of(c, id, "motions/" + m.name + ".csv", why);
    p.title = m.label +
              (d ? (c.upstream(id).value("synthetic", false) ? " (synthetic)" : " (record)") : " - " + why);
    if (d) p.series.push_back({m.label, d->col("time_s"), scaled(d->col("accel_m_s2"), 1.0 / kGravity)});
  }
  return save(c, f, "fig03_motions", "Processed ground accelerations (Fig. 3)");
}

json fig4(Context& c, const Study& st) {
  Figure f;
  f.title = fmt::format("Fig. 4 - response spectra, {} % damping", 100 * st.processing.spectrum_damping);
  Panel sa{"SA", "T (s)", "SA (g)", true, false, {}}, sd{"SD", "T (s)", "SD (m)", true, false, {}};
  for (const auto& m : st.motions) {
    std::string why;
    auto d = data_of(c, "spectrum/" + m.name, "spectra/" + m.name + ".csv", why);
    if (!d) continue;
    sa.series.push_back({m.label, d->col("period_s"), scaled(d->col("sa_m_s2"), 1.0 / kGravity)});
    sd.series.push_back({m.label, d->col("period_s"), d->col("sd_m")});
  }
  f.panels = {sa, sd};
  return save(c, f, "fig04_spectra", "Absolute-acceleration and displacement response spectra (Fig. 4)");
}

json fig_wall(Context& c, const Study& st, const TankSpec& t, double fill, const std::string& name) {
  Figure f;
  const double h =
      st.solver.config.coefh * std::sqrt(static_cast<double>(st.solver.config.dim)) * st.solver.config.dx;
  f.title = fmt::format(
      "Wall elevation {:.3f} m ({}h) inside the +x wall, {} tank, fill {} m: SPH vs analytic at the same x",
      st.solver.probe_inset_h * h, st.solver.probe_inset_h, t.label, fill);
  f.height_per_panel = 300;
  for (const auto& m : st.motions) {
    const StudyCase k{t.name, m.name, fill, fill_percent(t.tank, fill)};
    auto& p = f.panels.emplace_back();
    p.title = m.label;
    p.xlabel = "t (s, from the window start)";
    p.ylabel = "eta (m)";
    std::string why;
    if (auto s = data_of(c, "sph/" + k.id(), "cases/" + k.id() + "/probes.csv", why))
      p.series.push_back({"SPH", s->col("t_s"), s->col("eta_pos_m")});
    else
      p.title += " - SPH " + why;
    if (auto a = data_of(c, "analytic/" + k.id(), "cases/" + k.id() + "/analytic.csv", why))
      p.series.push_back({"analytic (Veletsos)", a->col("t_s"), a->col("eta_probe_pos_m")});
  }
  return save(c, f, name,
              fmt::format("Free-surface elevation {}h inside the +x wall, {} tank, {} m fill (Figs. 7, 8)",
                          st.solver.probe_inset_h, t.label, fill));
}

json fig_series(Context& c, const Study& st, const TankSpec& t, const std::vector<double>& fills,
                const std::string& column, double scale, const std::string& ylabel, const std::string& name,
                const std::string& caption) {
  Figure f;
  f.title = caption;
  f.height_per_panel = 350;
  for (double fill : fills) {
    auto& p = f.panels.emplace_back();
    p.title = fmt::format("{} tank, fill {} m", t.label, fill);
    p.xlabel = "t (s, from the window start)";
    p.ylabel = ylabel;
    for (const auto& m : st.motions) {
      const StudyCase k{t.name, m.name, fill, fill_percent(t.tank, fill)};
      std::string why;
      if (auto s = data_of(c, "sph/" + k.id(), "cases/" + k.id() + "/probes.csv", why))
        p.series.push_back({m.label, s->col("t_s"), scaled(s->col(column), scale)});
    }
  }
  return save(c, f, name, caption);
}

json fig_pressure(Context& c, const Study& st, const TankSpec& t, const std::string& name) {
  Figure f;
  const auto& m = st.motions.front();
  f.title = fmt::format("Wall pressure over height (+x wall, y = 0), {} tank, {}", t.label, m.label);
  f.height_per_panel = 420;
  for (double fill : st.case_fills) {
    const StudyCase k{t.name, m.name, fill, fill_percent(t.tank, fill)};
    auto& p = f.panels.emplace_back();
    p.title = fmt::format("fill {} m", fill);
    p.xlabel = "p (kPa)";
    p.ylabel = "z (m)";
    const std::string id = "sph/" + k.id();
    if (!succeeded(c.dep_status(id))) {
      p.title += " - SPH " + to_string(c.dep_status(id));
      continue;
    }
    for (const auto& rel : c.upstream(id).value("pressure_profiles", json::array())) {
      const auto d = read_csv(c.out_dir() / rel.get<std::string>());
      std::string label = rel.get<std::string>();
      label = label.substr(label.rfind('/') + 1);
      p.series.push_back({label, scaled(d.col("p_pos_Pa"), 1e-3), d.col("z_m"), "linespoints"});
    }
  }
  return save(c, f, name,
              fmt::format("Wall pressure profiles at the requested times, {} tank (Figs. 15, 16)", t.label));
}

std::vector<std::string> ids(const Study& st, const std::string& prefix, const TankSpec* t,
                             const std::vector<double>& fills) {
  std::vector<std::string> out;
  for (const auto& k : study_cases(st))
    if ((!t || k.tank == t->name) && std::find(fills.begin(), fills.end(), k.fill) != fills.end())
      out.push_back(prefix + k.id());
  return out;
}

double fill_with_pct(const Study& st, const std::string& pct) {
  for (double f : st.case_fills)
    if (fill_percent(st.tanks.front().tank, f) == pct) return f;
  return kNaN;
}

}  // namespace

void add_plot_tasks(TaskGraph& g, const StageEnv& env) {
  const Study st = env.study;
  if (!st.outputs.plots) return;
  std::vector<std::string> mids, sids;
  for (const auto& m : st.motions) mids.push_back("motion/" + m.name), sids.push_back("spectrum/" + m.name);
  g.add(
      {.id = "plot/fig03", .kind = "plot", .deps = mids, .runs_after_failure = true, .run = [st](Context& c) {
         return fig3(c, st);
       }});
  g.add(
      {.id = "plot/fig04", .kind = "plot", .deps = sids, .runs_after_failure = true, .run = [st](Context& c) {
         return fig4(c, st);
       }});
  const double f67 = std::isfinite(fill_with_pct(st, "67")) ? fill_with_pct(st, "67") : st.case_fills.front();
  const double f95 = std::isfinite(fill_with_pct(st, "95")) ? fill_with_pct(st, "95") : st.case_fills.back();
  for (std::size_t i = 0; i < st.tanks.size(); ++i) {
    const TankSpec t = st.tanks[i];
    const auto n = [&](int base, const std::string& what) {
      return i < 2 ? fmt::format("fig{:02d}_{}_{}", base + static_cast<int>(i), t.name, what)
                   : fmt::format("fig{:02d}x_{}_{}", base, t.name, what);
    };
    auto wall = ids(st, "sph/", &t, {f67});
    const auto an = ids(st, "analytic/", &t, {f67});
    wall.insert(wall.end(), an.begin(), an.end());
    g.add({.id = "plot/" + n(7, "wall_elevation"),
           .kind = "plot",
           .deps = wall,
           .runs_after_failure = true,
           .run = [st, t, f67, name = n(7, "wall_elevation")](Context& c) {
             return fig_wall(c, st, t, f67, name);
           }});
    g.add({.id = "plot/" + n(11, "kinetic_energy"),
           .kind = "plot",
           .deps = ids(st, "sph/", &t, st.case_fills),
           .runs_after_failure = true,
           .run = [st, t, name = n(11, "kinetic_energy")](Context& c) {
             return fig_series(
                 c, st, t, st.case_fills, "ke_J_per_kg", 1.0, "kinetic energy per unit mass (J/kg)", name,
                 "Kinetic energy of the liquid per unit mass, relative to the tank (Figs. 11, 12)");
           }});
    g.add({.id = "plot/" + n(13, "roof_force"),
           .kind = "plot",
           .deps = ids(st, "sph/", &t, {f95}),
           .runs_after_failure = true,
           .run = [st, t, f95, name = n(13, "roof_force")](Context& c) {
             return fig_series(c, st, t, {f95}, "roof_force_N", 1e-3, "roof force (kN)", name,
                               "Vertical force of the liquid on the roof (Figs. 13, 14)");
           }});
    std::vector<std::string> pdeps;
    for (double f : st.case_fills)
      pdeps.push_back("sph/" + StudyCase{t.name, st.motions.front().name, f, fill_percent(t.tank, f)}.id());
    g.add(
        {.id = "plot/" + n(15, "wall_pressure"),
         .kind = "plot",
         .deps = pdeps,
         .runs_after_failure = true,
         .run = [st, t, name = n(15, "wall_pressure")](Context& c) { return fig_pressure(c, st, t, name); }});
  }
}

}  // namespace slosh::pipeline::detail
