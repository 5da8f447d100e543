// Stages table1, table2, table3: Markdown and CSV with the paper's values in adjacent columns; failed cases
// appear as failed rows with their error (these tasks run after failures).
#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "stages.hpp"

namespace slosh::pipeline::detail {

namespace {

/// "Kobe 1995" plus " (synthetic)" / " (SYNTHETIC FALLBACK)" from the motion task's outputs.
std::string motion_cell(const Context& c, const MotionSpec& m) {
  const std::string id = "motion/" + m.name;
  if (!succeeded(c.dep_status(id))) return m.label + " (motion failed)";
  const auto& o = c.upstream(id);
  if (o.value("fallback", false)) return m.label + " (SYNTHETIC FALLBACK)";
  if (o.value("synthetic", false)) return m.label + " (synthetic)";
  return m.label + " (record)";
}

std::string source_of(const Context& c, const MotionSpec& m) {
  const std::string id = "motion/" + m.name;
  if (!succeeded(c.dep_status(id))) return "failed";
  const auto& o = c.upstream(id);
  return o.value("fallback", false)    ? "synthetic fallback"
         : o.value("synthetic", false) ? "synthetic"
                                       : "record";
}

std::string csv_cell(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch == '\n' ? ' ' : ch);
  return o + "\"";
}

std::string md_cell(std::string s) {
  for (auto& ch : s)
    if (ch == '|' || ch == '\n') ch = ch == '|' ? '/' : ' ';
  return s;
}

/// The value of `key` in the outputs of task `id`, or the reason it has none ("FAILED: ...").
struct Cell {
  bool ok = false;
  double v = kNaN;
  std::string why;
};
Cell value_of(const Context& c, const std::string& id, const std::string& key) {
  if (!succeeded(c.dep_status(id))) {
    const std::string e = c.dep_error(id);
    return {false, kNaN, fmt::format("{}: {}", to_string(c.dep_status(id)), e.substr(0, 160))};
  }
  const auto& o = c.upstream(id);
  if (!o.contains(key) || o[key].is_null()) return {true, kNaN, ""};
  return {true, o[key].get<double>(), ""};
}

std::string show(const Cell& x, int digits, double scale = 1.0) {
  return x.ok ? num(x.v * scale, digits) : "FAILED";
}

/// "0.638 m (2h)": where the study reads the wall elevation.
std::string probe_where(const Study& s) {
  const double h =
      s.solver.config.coefh * std::sqrt(static_cast<double>(s.solver.config.dim)) * s.solver.config.dx;
  return fmt::format("{:.3f} m ({}h)", s.solver.probe_inset_h * h, s.solver.probe_inset_h);
}

std::string main_fill_pct(const Study& s) {
  for (const auto& t : s.tanks)
    for (double f : s.case_fills)
      if (fill_percent(t.tank, f) == "67") return "67";
  return fill_percent(s.tanks.front().tank, s.case_fills.front());
}

json write_table(Context& c, const std::string& name, const std::string& md, const std::string& csv) {
  c.write_text("tables/" + name + ".md", md);
  c.write_text("tables/" + name + ".csv", csv);
  return {{"files", {"tables/" + name + ".md", "tables/" + name + ".csv"}}};
}

json table1(Context& c, const Study& st) {
  const std::string pct = main_fill_pct(st);
  std::ostringstream md, csv;
  md << fmt::format(
      "# Table 1 - correlation coefficient SPH vs analytic (Veletsos) wall elevation, {} % fill\n\n", pct);
  md << fmt::format(
      "Pearson r over the simulated window of the wall elevation read {} inside the +x wall (the SPH probe "
      "line: {} smoothing lengths, clear of the layer that dynamic boundary particles pin); the analytic "
      "model is evaluated at the same x.\n\n",
      probe_where(st), st.solver.probe_inset_h);
  md << "| motion |";
  for (const auto& t : st.tanks) md << fmt::format(" {0} (ours) | {0} (paper) |", t.label);
  md << "\n|---|";
  for (std::size_t i = 0; i < st.tanks.size(); ++i) md << "---|---|";
  md << "\n";
  csv << "motion,motion_source,tank,fill_pct,corr_sph_analytic,corr_paper,status,error\n";
  std::vector<std::string> failures;
  for (const auto& m : st.motions) {
    md << "| " << md_cell(motion_cell(c, m)) << " |";
    for (const auto& t : st.tanks) {
      StudyCase k{t.name, m.name, 0.0, pct};
      const Cell r = value_of(c, "compare/" + k.id(), "corr_pos");
      const double paper = paper_table1(t.label, m.name);
      md << " " << show(r, 4) << " | " << num(paper, 4) << " |";
      csv << fmt::format("{},{},{},{},{},{},{},{}\n", m.name, source_of(c, m), t.name, pct,
                         r.ok ? num(r.v, 6) : "", std::isfinite(paper) ? num(paper, 4) : "",
                         r.ok ? "ok" : "failed", csv_cell(r.why));
      if (!r.ok) failures.push_back(fmt::format("{}: {}", k.id(), r.why));
    }
    md << "\n";
  }
  for (const auto& f : failures) md << "\n- FAILED " << md_cell(f);
  md << "\n";
  auto out = write_table(c, "table1", md.str(), csv.str());
  out["failed_rows"] = failures.size();
  return out;
}

json table2(Context& c, const Study& st, const std::vector<std::string>& fd_ids) {
  std::ostringstream md, csv;
  md << "# Table 2 - fundamental sloshing period (s)\n\nAnalytic: exact linear potential flow "
        "(docs/analytic.md "
        "section 2).";
  if (!fd_ids.empty())
    md << " SPH: "
       << (shares_packing(st)
               ? "free decay after a resonant pulse from the relaxed rest state (damped-sinusoid "
                 "fit to the base shear from half a period after the pulse)."
               : "free decay of a first-mode tilt (zero-crossing fit of the antisymmetric wall "
                 "elevation (eta+ - eta-)/2 from T1/2 on).");
  md << "\n\n| fill |";
  for (const auto& t : st.tanks) md << fmt::format(" {0} analytic | {0} SPH | {0} paper |", t.label);
  md << "\n|---|";
  for (std::size_t i = 0; i < st.tanks.size(); ++i) md << "---|---|---|";
  md << "\n";
  csv << "tank,fill_m,fill_pct,period_analytic_s,period_sph_s,damping_sph,period_paper_s,status,error\n";
  const bool periods_ok = succeeded(c.dep_status("periods"));
  for (double f : st.period_fills) {
    md << fmt::format("| {} m ({} %) |", f, fill_percent(st.tanks.front().tank, f));
    for (const auto& t : st.tanks) {
      const std::string pct = fill_percent(t.tank, f);
      double an = kNaN;
      if (periods_ok) an = c.upstream("periods")["analytic"][t.name][pct].get<double>();
      const std::string fid = "freedecay/" + t.name + "-" + pct;
      Cell sph{true, kNaN, ""}, zeta{true, kNaN, ""};
      if (std::find(fd_ids.begin(), fd_ids.end(), fid) != fd_ids.end()) {
        sph = value_of(c, fid, "period_s");
        zeta = value_of(c, fid, "damping_ratio");
      }
      const double paper = paper_table2(t.label, pct);
      md << " " << (periods_ok ? num(an, 4) : "FAILED") << " | " << show(sph, 4) << " | " << num(paper, 3)
         << " |";
      csv << fmt::format("{},{},{},{},{},{},{},{},{}\n", t.name, f, pct, num(an, 6),
                         sph.ok ? num(sph.v, 6) : "", zeta.ok ? num(zeta.v, 6) : "", num(paper, 3),
                         (periods_ok && sph.ok) ? "ok" : "failed",
                         csv_cell(periods_ok ? sph.why : c.dep_error("periods")));
    }
    md << "\n";
  }
  return write_table(c, "table2", md.str(), csv.str());
}

/// Flags of one compare task ("amplitude" or "roof" cells), with the reasons.
std::vector<std::string> flags_of(const Context& c, const std::string& id, const std::string& cell) {
  std::vector<std::string> out;
  if (!succeeded(c.dep_status(id))) return out;
  for (const auto& f : c.upstream(id).value("flags", json::array()))
    if (f.value("cell", "") == cell) out.push_back(f.value("why", ""));
  return out;
}

json table3(Context& c, const Study& st) {
  std::ostringstream md, csv;
  md << fmt::format(
      "# Table 3 - maximum wave amplitude at the wall and maximum roof force\n\n"
      "Amplitude: max over both walls of the SPH free-surface elevation above the still level (m), "
      "extrapolated to the wall from the lines {0} and {0} + h inside it: the tilt -(a_g/g) x removed, "
      "eta_w + c s^2 fitted (s: distance from the wall; the sloshing modes have d eta/dx = 0 at a wall), the "
      "tilt at the wall added back; analytic: Veletsos at the wall. Roof force: max upward SPH force "
      "on "
      "the roof over every time step (kN). Cells marked (!) are not resolved at this dx, or liquid left the "
      "tank in that case (footnotes); their "
      "numbers are kept beside the flag.\n\n",
      probe_where(st));
  md << "| fill | motion |";
  for (const auto& t : st.tanks)
    md << fmt::format(
        " {0} SPH amp. | {0} analytic amp. | {0} paper amp. | {0} SPH roof kN | {0} paper roof kN |",
        t.label);
  md << "\n|---|---|";
  for (std::size_t i = 0; i < st.tanks.size(); ++i) md << "---|---|---|---|---|";
  md << "\n";
  csv << "tank,fill_m,fill_pct,motion,motion_source,amp_sph_m,amp_analytic_m,amp_paper_m,roof_sph_kN,roof_"
         "paper_kN,status,error,amp_sph_probe_m,amp_analytic_probe_m,roof_impulse_max_Ns,roof_impulse_window_"
         "s,amp_flag,roof_flag\n";
  std::vector<std::string> failures, notes;
  auto flagged = [&](const std::vector<std::string>& why, const std::string& cell) {
    for (const auto& w : why)
      if (std::find(notes.begin(), notes.end(), w) == notes.end()) notes.push_back(w);
    return why.empty() ? cell : cell + " (!)";
  };
  for (double f : st.case_fills)
    for (const auto& m : st.motions) {
      md << fmt::format("| {} m ({} %) | {} |", f, fill_percent(st.tanks.front().tank, f),
                        md_cell(motion_cell(c, m)));
      for (const auto& t : st.tanks) {
        const StudyCase k{t.name, m.name, f, fill_percent(t.tank, f)};
        const std::string id = "compare/" + k.id();
        const Cell amp = value_of(c, id, "sph_eta_wall_max_m"),
                   an = value_of(c, id, "analytic_eta_wall_max_m");
        const Cell amp1 = value_of(c, id, "sph_eta_max_m"), an1 = value_of(c, id, "analytic_eta_max_m");
        const Cell roof = value_of(c, id, "sph_roof_force_max_kN"),
                   imp = value_of(c, id, "sph_roof_impulse_max_Ns");
        const Cell win = value_of(c, id, "roof_impulse_window_s");
        const auto amp_flags = flags_of(c, id, "amplitude"), roof_flags = flags_of(c, id, "roof");
        const auto p = paper_table3(t.label, k.pct, m.name);
        const double pa = p.found ? p.amplitude_m : kNaN, pr = p.found ? p.roof_kN : kNaN;
        md << " " << flagged(amp_flags, show(amp, 3)) << " | " << show(an, 3) << " | " << num(pa, 2) << " | "
           << flagged(roof_flags, show(roof, 2)) << " | " << num(pr, 2) << " |";
        auto cell = [](const Cell& x, int d) { return x.ok ? num(x.v, d) : std::string(); };
        auto join = [](const std::vector<std::string>& v) {
          std::string o;
          for (const auto& w : v) o += (o.empty() ? "" : "; ") + w;
          return o;
        };
        csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", t.name, f, k.pct,
                           m.name, source_of(c, m), cell(amp, 6), cell(an, 6), p.found ? num(pa, 2) : "",
                           cell(roof, 4), p.found ? num(pr, 2) : "", amp.ok ? "ok" : "failed",
                           csv_cell(amp.why), cell(amp1, 6), cell(an1, 6), cell(imp, 4), cell(win, 3),
                           csv_cell(join(amp_flags)), csv_cell(join(roof_flags)));
        if (!amp.ok) failures.push_back(fmt::format("{}: {}", k.id(), amp.why));
      }
      md << "\n";
    }
  for (const auto& n : notes) md << "\n- (!) " << md_cell(n);
  if (!notes.empty()) md << "\n";
  for (const auto& fl : failures) md << "\n- FAILED " << md_cell(fl);
  md << "\n";
  auto out = write_table(c, "table3", md.str(), csv.str());
  out["failed_rows"] = failures.size();
  out["flagged"] = notes;
  return out;
}

}  // namespace

void add_table_tasks(TaskGraph& g, const StageEnv& env) {
  const Study st = env.study;
  std::vector<std::string> motion_ids, compare67, compare_all, fd_ids;
  for (const auto& m : st.motions) motion_ids.push_back("motion/" + m.name);
  const std::string pct = main_fill_pct(st);
  for (const auto& k : study_cases(st)) {
    compare_all.push_back("compare/" + k.id());
    if (k.pct == pct) compare67.push_back("compare/" + k.id());
  }
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.task(i).kind == "freedecay") fd_ids.push_back(g.task(i).id);
  auto deps = [&](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  g.add({.id = "table1",
         .kind = "table",
         .deps = deps(motion_ids, compare67),
         .version = "2",
         .runs_after_failure = true,
         .run = [st](Context& c) { return table1(c, st); }});
  std::vector<std::string> t2deps = fd_ids;
  t2deps.push_back("periods");
  g.add({.id = "table2",
         .kind = "table",
         .deps = t2deps,
         .version = "1",
         .runs_after_failure = true,
         .run = [st, fd_ids](Context& c) { return table2(c, st, fd_ids); }});
  g.add({.id = "table3",
         .kind = "table",
         .deps = deps(motion_ids, compare_all),
         .version = "2",
         .runs_after_failure = true,
         .run = [st](Context& c) { return table3(c, st); }});
}

}  // namespace slosh::pipeline::detail
