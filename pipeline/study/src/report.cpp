// Stage report: OUT/report.html, one self-contained page (PNG as base64 data URIs) with the tables, the
// figures, the motions (synthetic stand-ins labelled with M, R, stress drop, kappa0, seed), the preset and
// what it cannot resolve, how each number was made, the inputs, and the verification table (`slosh verify`)
// when a verify.json exists.
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "slosh/common/io.hpp"
#include "slosh/pipeline/html.hpp"
#include "stages.hpp"

namespace slosh::pipeline::detail {

using html::base64;
using html::html_escape;
namespace fs = std::filesystem;

namespace {

/// The small Markdown subset our tables use: '# ' headings, '|' rows (second row = rule), '- ' items, text.
std::string md_to_html(const std::string& md) {
  std::ostringstream o;
  bool in_table = false, header = false;
  for (const auto& line : split_lines(md)) {
    if (line.rfind("|", 0) == 0) {
      if (line.rfind("|---", 0) == 0) continue;
      if (!in_table) o << "<table>\n", in_table = header = true;
      std::vector<std::string> cells;
      std::stringstream ss(line.substr(1));
      for (std::string cell; std::getline(ss, cell, '|');) cells.push_back(cell);
      o << "<tr>";
      for (const auto& cell : cells) {
        const bool bad = cell.find("FAILED") != std::string::npos ||
                         cell.find("FALLBACK") != std::string::npos || cell.find("(!)") != std::string::npos;
        o << (header ? "<th>"
              : bad  ? "<td class=bad>"
                     : "<td>")
          << html_escape(cell) << (header ? "</th>" : "</td>");
      }
      o << "</tr>\n";
      header = false;
      continue;
    }
    if (in_table) o << "</table>\n", in_table = false;
    if (line.rfind("# ", 0) == 0)
      o << "<h3>" << html_escape(line.substr(2)) << "</h3>\n";
    else if (line.rfind("- ", 0) == 0)
      o << "<p class=bad>" << html_escape(line.substr(2)) << "</p>\n";
    else if (!line.empty())
      o << "<p>" << html_escape(line) << "</p>\n";
  }
  if (in_table) o << "</table>\n";
  return o.str();
}

void motions_section(std::ostream& o, const Context& c, const Study& st) {
  o << "<h2 id=motions>Motions</h2>\n<table><tr><th>motion</th><th>source</th><th>original PGA (g)</th>"
       "<th>scale factor</th><th>PGA used (g)</th><th>dt (s)</th><th>5-95 % Arias "
       "(s)</th><th>note</th></tr>\n";
  for (const auto& m : st.motions) {
    const std::string id = "motion/" + m.name;
    if (!succeeded(c.dep_status(id))) {
      o << "<tr><td>" << html_escape(m.label)
        << "</td><td class=bad colspan=7>FAILED: " << html_escape(c.dep_error(id)) << "</td></tr>\n";
      continue;
    }
    const auto& u = c.upstream(id);
    std::string src = html_escape(u.value("describe", ""));
    if (u.value("fallback", false))
      src = "<b class=bad>SYNTHETIC FALLBACK</b> (record file " + html_escape(m.file) + " not found): " + src;
    else if (u.value("synthetic", false))
      src = "<b>synthetic</b>: " + src;
    o << fmt::format(
        "<tr><td>{}</td><td>{}</td><td>{:.3f}</td><td>{:.4f}</td><td>{:.3f}</td><td>{}</td><td>{:.2f} - "
        "{:.2f}</td><td>{}</td></tr>\n",
        html_escape(m.label), src, u.value("original_pga_m_s2", 0.0) / kGravity, u.value("scale_factor", 0.0),
        u.value("pga_m_s2", 0.0) / kGravity, u.value("dt", 0.0), u.value("arias_t5", 0.0),
        u.value("arias_t95", 0.0), html_escape(m.note));
  }
  o << "</table>\n";
}

/// The free-decay check's period against linear theory and its damping by the four estimates (three after
/// a pulse; stage_periods.cpp, free_decay_measure).
std::string damping_paragraph(const std::string& id, const json& u, double analytic_damping) {
  const auto val = [&](const char* key, int digits) {
    return u.contains(key) ? num(u[key].get<double>(), digits) : std::string("—");
  };
  const std::string err =
      u.contains("period_error") ? fmt::format("{:+.1f} %", 100 * u["period_error"].get<double>()) : "—";
  if (u.value("start", "tilt") == "pulse")
    return fmt::format(
        "<p><b>Measured numerical damping</b> ({}): a resonant pulse of {} cycles of {} g at the linear "
        "first-mode period from the relaxed rest state, then free decay, {} s in all, with these settings: "
        "period {} s against the linear {} s (error {}) and damping ratio {} of critical from a "
        "damped-sinusoid fit to the base shear, {} from the same fit to the wall elevation, {} from the "
        "decrement of the sloshing energy (all from {:.2f} s on, half a period after the pulse; water: "
        "0.005; the analytic model uses {}).</p>\n",
        html_escape(id), u.value("pulse_cycles", 0), u.value("pulse_a0_g", 0.0), u.value("duration_s", 0.0),
        val("period_s", 4), val("period_linear_s", 4), err, val("damping_shear_fit", 4),
        val("damping_eta_fit", 4), val("damping_energy", 4), u.value("from_s", 0.0), analytic_damping);
  return fmt::format(
      "<p><b>Measured numerical damping</b> ({}): free decay of a {} m first-mode tilt over {} s with these "
      "settings: period {} s against the linear {} s (error {}); damping ratio {} of critical from the "
      "half-cycle peaks of the antisymmetric wall elevation, {} from a damped-sinusoid fit to the base "
      "shear, {} from the same fit to the wall elevation, {} from the decrement of the sloshing energy (all "
      "from T1/2 on; water: 0.005; the analytic model uses {}).</p>\n",
      html_escape(id), u.value("amplitude_m", 0.0), u.value("duration_s", 0.0), val("period_s", 4),
      val("period_linear_s", 4), err, val("damping_ratio", 4), val("damping_shear_fit", 4),
      val("damping_eta_fit", 4), val("damping_energy", 4), analytic_damping);
}

void preset_section(std::ostream& o, const Context& c, const Study& st, const std::vector<std::string>& fd) {
  o << "<h2 id=preset>Preset and resolution</h2>\n<p>Preset <b>" << html_escape(st.preset) << "</b>.";
  for (const auto& p : builtin_presets())
    if (p.name == st.preset) o << " " << html_escape(p.summary) << ".";
  o << "</p>\n<p>" << html_escape(resolution_notes(st)) << "</p>\n";
  if (fd.empty())
    o << "<p>Numerical damping: not measured in this run (periods.damping_check = false and "
         "periods.sph_free_decay "
         "= false); set periods.damping_check = true for a free-decay run with these settings.</p>\n";
  for (const auto& id : fd) {
    if (!succeeded(c.dep_status(id))) {
      o << "<p class=bad>Free-decay damping check " << html_escape(id) << " " << to_string(c.dep_status(id))
        << ": " << html_escape(c.dep_error(id)) << "</p>\n";
      continue;
    }
    o << damping_paragraph(id, c.upstream(id), st.analytic.damping);
  }
  o << "<p>Settings changed from the study file, in order:</p><ul>\n";
  for (const auto& a : st.applied) o << "<li><code>" << html_escape(a) << "</code></li>\n";
  o << "</ul>\n<p>Built-in presets:</p><ul>\n";
  for (const auto& p : builtin_presets()) {
    o << "<li><b>" << html_escape(p.name) << "</b>: " << html_escape(p.summary) << " (";
    for (std::size_t i = 0; i < p.settings.size(); ++i)
      o << (i ? ", " : "") << "<code>" << html_escape(p.settings[i].first + "=" + p.settings[i].second)
        << "</code>";
    o << ")</li>\n";
  }
  o << "</ul>\n";
}

/// Where the wall elevation is read, the freeboard each case actually has, and the roof impact as peak and
/// impulse; cases the resolution cannot resolve are named (docs/solver.md section 3).
void measurement_section(std::ostream& o, const Context& c, const Study& st) {
  const double h =
      st.solver.config.coefh * std::sqrt(static_cast<double>(st.solver.config.dim)) * st.solver.config.dx;
  o << "<h2 id=measurements>Wall elevation, freeboard and roof impact</h2>\n";
  o << fmt::format(
      "<p>The wall elevation is read on vertical lines {0:.3f} m ({1}h, h = {2:.3f} m) and {3:.3f} m inside "
      "the walls normal to x (central plane; cylinder: theta = 0 and pi): a line at h lies in the liquid "
      "layer that dynamic boundary particles pin and reads 25-40 % low. The analytic model is evaluated at "
      "the same x. Table 3's amplitude at the wall is extrapolated through the two lines: the tank-frame "
      "tilt -(a_g/g) x removed, eta_w + c s^2 fitted (s: distance from the wall; the sloshing modes have "
      "d eta/dx = 0 at a vertical wall), the tilt at the wall added back. The roof force is the peak over "
      "every time step and its impulse is summed over the steps (an impact lasts milliseconds).</p>\n",
      st.solver.probe_inset_h * h, st.solver.probe_inset_h, h, (st.solver.probe_inset_h + 1) * h);
  o << "<table><tr><th>case</th><th>still depth (m)</th><th>freeboard (m)</th><th>2h (m)</th>"
       "<th>liquid volume (m^3)</th><th>max roof force (kN)</th><th>largest roof impulse (N s)</th>"
       "<th>resolution</th></tr>\n";
  for (const auto& k : study_cases(st)) {
    const std::string sid = "sph/" + k.id(), cid = "compare/" + k.id();
    if (!succeeded(c.dep_status(sid)) || !succeeded(c.dep_status(cid))) continue;
    const auto &s = c.upstream(sid), &m = c.upstream(cid);
    std::string flags;
    for (const auto& f : m.value("flags", json::array())) flags += f.value("why", "") + ". ";
    o << fmt::format(
        "<tr><td>{}</td><td>{:.4f}</td><td>{:.4f}</td><td>{:.3f}</td><td>{:.4g}</td><td>{:.2f}</td>"
        "<td>{:.4g} (over {:.3g} s)</td><td{}>{}</td></tr>\n",
        html_escape(k.id()), s.value("still_depth_m", 0.0), s.value("freeboard_m", 0.0),
        2 * s.value("h_m", 0.0), s.value("liquid_volume_m3", 0.0), m.value("sph_roof_force_max_kN", 0.0),
        m.value("sph_roof_impulse_max_Ns", 0.0), m.value("roof_impulse_window_s", 0.0),
        flags.empty() ? "" : " class=bad",
        flags.empty() ? "resolved"
                      : html_escape(flags + "The roof interacts with still water at this resolution"));
  }
  o << "</table>\n";
}

void verify_section(std::ostream& o, const fs::path& file) {
  // Hook for the verification harness (pipeline/verify): its verify.json, rendered generically.
  o << "<h2 id=verification>Verification</h2>\n";
  std::error_code ec;
  if (file.empty() || !fs::exists(file, ec)) {
    o << "<p>No verify.json found (run <code>slosh verify --out OUT</code>, or pass <code>--verify "
         "FILE</code>): "
         "this section shows the verification table when one exists.</p>\n";
    return;
  }
  json v;
  try {
    v = json::parse(read_text_file(file));
  } catch (const std::exception& e) {
    o << "<p class=bad>" << html_escape(file.string()) << ": " << html_escape(e.what()) << "</p>\n";
    return;
  }
  o << "<p>From " << html_escape(file.string()) << ".</p>\n";
  const json* rows =
      v.is_array() ? &v : (v.contains("cases") && v["cases"].is_array() ? &v["cases"] : nullptr);
  if (!rows || rows->empty() || !(*rows)[0].is_object()) {
    o << "<pre>" << html_escape(v.dump(1)) << "</pre>\n";
    return;
  }
  std::vector<std::string> keys;
  for (const auto& r : *rows)
    for (auto it = r.begin(); it != r.end(); ++it)
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end() && !it.value().is_structured())
        keys.push_back(it.key());
  o << "<table><tr>";
  for (const auto& k : keys) o << "<th>" << html_escape(k) << "</th>";
  o << "</tr>\n";
  for (const auto& r : *rows) {
    const bool failed = r.contains("pass") && r["pass"].is_boolean() && !r["pass"].get<bool>();
    o << (failed ? "<tr class=bad>" : "<tr>");
    for (const auto& k : keys)
      o << "<td>"
        << (r.contains(k) ? html_escape(r[k].is_string() ? r[k].get<std::string>() : r[k].dump()) : "")
        << "</td>";
    o << "</tr>\n";
  }
  o << "</table>\n";
}

const char* kHow =
    "<h2 id=how>How each number was made</h2><ul>"
    "<li><b>Motions</b>: read (PEER AT2, two-column, ...) or synthesized (stochastic point source, Boore "
    "2003), "
    "baseline-corrected, scaled to the target PGA (spectra component); OUT/motions/NAME.csv.</li>"
    "<li><b>Spectra</b>: Nigam-Jennings piecewise-exact SDOF response at the study damping; "
    "OUT/spectra/NAME.csv.</li>"
    "<li><b>Table 2</b>: first sloshing mode of exact linear potential flow, w^2 = g k tanh(k H) "
    "(docs/analytic.md 2); "
    "SPH periods (when run) from a free decay: the mean upward zero-crossing interval after a released "
    "tilt, or, on a relaxed packing, the base-shear fit after a resonant pulse.</li>"
    "<li><b>SPH</b>: WCSPH (docs/solver.md) over the strong-motion window, from rest, tank frame; the "
    "still-water "
    "depth is the requested one exactly (the liquid layers are D / round(D/dx) apart); wall elevation on "
    "vertical probe lines 2h and 3h inside the walls (solver.probe_inset_h, y = 0), extrapolated to the "
    "wall as eta_w + c s^2 after removing the tank-frame tilt -(a_g/g) x.</li>"
    "<li><b>Analytic</b>: Veletsos (1984) modal time history on the same window from rest, evaluated at the "
    "SPH probe's x position (and at the wall for Table 3).</li>"
    "<li><b>Table 1</b>: Pearson correlation of SPH and analytic elevation at the +x probe line over the "
    "simulated window (SPH linearly interpolated onto the motion's samples).</li>"
    "<li><b>Table 3</b>: maximum over both walls of the SPH elevation above the still level, extrapolated to "
    "the wall; roof force = max upward force of the liquid on the roof particles over every time step "
    "(momentum-consistent pair forces); cells the resolution cannot resolve are flagged (!).</li>"
    "<li>The paper's values (docs/study.md §6) are printed beside ours; nothing is tuned to match "
    "them.</li></ul>\n";

}  // namespace

void add_report_task(TaskGraph& g, const StageEnv& env) {
  std::vector<std::string> deps;
  for (std::size_t i = 0; i < g.size(); ++i) deps.push_back(g.task(i).id);
  const Study st = env.study;
  fs::path verify = env.verify_json;
  json in = {{"settings", st.settings_json()}, {"applied", st.applied}};
  in["study_text_fnv1a64"] = st.file.empty() ? std::string() : fnv1a64_hex(read_text_file(st.file));
  in["verify"] = verify.string();
  std::error_code ec;
  if (!verify.empty() && fs::exists(verify, ec)) in["verify_fnv1a64"] = fnv1a64_hex(read_text_file(verify));
  g.add({.id = "report",
         .kind = "report",
         .deps = deps,
         .inputs = in,
         .version = "2",
         .runs_after_failure = true,
         .run = [st, deps, verify](Context& c) {
           std::vector<std::string> fd;
           for (const auto& d : deps)
             if (d.rfind("freedecay/", 0) == 0) fd.push_back(d);
           std::ostringstream o;
           o << "<!doctype html><html><head><meta charset=utf-8><title>"
             << html_escape(st.title.empty() ? st.name : st.title)
             << "</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
                "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
                "font-size:90%}.bad{color:#b00000}img{max-width:100%}pre{background:#f4f4f4;padding:.5em;"
                "overflow:auto;font-size:80%}</style></head><body>\n";
           o << "<h1>" << html_escape(st.title.empty() ? st.name : st.title) << "</h1>\n<p>"
             << html_escape(st.description) << "</p>\n<p>Generated " << utc_now() << " by slosh "
             << SLOSH_VERSION << ", preset <b>" << html_escape(st.preset) << "</b>.</p>\n";
           std::vector<std::string> bad;
           for (const auto& d : deps)
             if (!succeeded(c.dep_status(d)))
               bad.push_back(d + ": " + to_string(c.dep_status(d)) + " " + c.dep_error(d));
           o << "<p>" << deps.size() - bad.size() << " of " << deps.size() << " tasks succeeded.</p>\n";
           for (const auto& b : bad) o << "<p class=bad>" << html_escape(b) << "</p>\n";
           o << "<h2 id=tables>Tables</h2>\n";
           for (const char* t : {"table1", "table2", "table3"}) {
             const fs::path p = c.out_dir() / "tables" / (std::string(t) + ".md");
             std::error_code e2;
             if (succeeded(c.dep_status(t)) && fs::exists(p, e2))
               o << md_to_html(read_text_file(p));
             else
               o << "<p class=bad>" << t << " missing: " << html_escape(c.dep_error(t)) << "</p>\n";
           }
           motions_section(o, c, st);
           measurement_section(o, c, st);
           preset_section(o, c, st, fd);
           o << "<h2 id=figures>Figures</h2>\n";
           for (const auto& d : deps) {
             if (d.rfind("plot/", 0) != 0) continue;
             if (!succeeded(c.dep_status(d))) {
               o << "<p class=bad>" << html_escape(d) << ": " << html_escape(c.dep_error(d)) << "</p>\n";
               continue;
             }
             const auto& u = c.upstream(d);
             const std::string rel = u["files"][0].get<std::string>();
             o << "<figure><img alt=\"" << html_escape(rel) << "\" src=\"data:image/png;base64,"
               << base64(read_text_file(c.out_dir() / rel)) << "\"><figcaption>"
               << html_escape(u.value("caption", rel)) << " - " << html_escape(rel)
               << "</figcaption></figure>\n";
           }
           o << "<p>Fig. 10 (3D views): VTK particle files for ParaView in OUT/cases/CASE/vtk/ when "
                "solver.vtk_dt > 0 "
             << (st.solver.config.vtk_dt > 0 ? "(on in this run)."
                                             : "(off in this run; --set solver.vtk_dt=0.1).")
             << "</p>\n";
           verify_section(o, verify.empty() ? c.out_dir() / "verify.json" : verify);
           o << kHow;
           o << "<h2 id=inputs>Inputs</h2>\n<p>Study file: " << html_escape(st.file.string()) << "</p>\n";
           if (!st.file.empty()) o << "<pre>" << html_escape(read_text_file(st.file)) << "</pre>\n";
           o << "<p>Every setting (after preset and overrides):</p><pre>";
           for (const auto& [k, v] : list_settings(st)) o << html_escape(k + " = " + v) << "\n";
           o << "</pre>\n</body></html>\n";
           c.write_text("report.html", o.str());
           return json{{"files", {"report.html"}}, {"failed_tasks", bad.size()}};
         }});
}

}  // namespace slosh::pipeline::detail
