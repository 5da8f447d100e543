// JSON and text forms of the analytic results.
#include "slosh/analytic/report.hpp"

#include <cmath>

#include <fmt/format.h>

namespace slosh::analytic {

namespace {
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json models_json(const std::vector<MechanicalModel>& models) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& m : models) {
    nlohmann::json j;
    if (m.applicable) {
      j["impulsive"] = {{"mass_ratio", m.impulsive_mass_ratio},
                        {"height_ebp_ratio", m.impulsive_height_ebp_ratio},
                        {"height_ibp_ratio", m.impulsive_height_ibp_ratio}};
    } else {
      j["impulsive"] = nullptr;
    }
    j["convective"] = nlohmann::json::array();
    for (const auto& c : m.convective)
      j["convective"].push_back({{"mode", c.mode},
                                 {"period_s", c.period},
                                 {"mass_ratio", c.mass_ratio},
                                 {"height_ebp_ratio", c.height_ebp_ratio},
                                 {"height_ibp_ratio", c.height_ibp_ratio}});
    j["source"] = m.source;
    j["from_memory"] = m.from_memory;
    j["applicable"] = m.applicable;
    if (!m.note.empty()) j["note"] = m.note;
    out[m.name] = j;
  }
  return out;
}

std::string models_text(const std::vector<MechanicalModel>& models, const Tank& tank, double depth) {
  std::string s = fmt::format("# tank {}, liquid depth {} m, liquid mass {:.6g} kg (rho = 1000 kg/m3)\n",
                              tank.spec(), depth, tank.liquid_mass(depth));
  s += "# masses as fractions of the liquid mass, heights as fractions of the depth; EBP/IBP = "
       "excluding/including "
       "base pressure; [M] = formula as quoted (from memory) in docs/analytic.md\n";
  s += fmt::format("{:<16} {:<11} {:>8} {:>8} {:>8} {:>4} {:>9}\n", "model", "part", "mass", "h_EBP", "h_IBP",
                   "mode", "period_s");
  for (const auto& m : models) {
    const std::string name = m.name + (m.from_memory ? " [M]" : "");
    if (!m.applicable) {
      s += fmt::format("{:<16} n/a: {}\n", name, m.note);
      continue;
    }
    double sum = m.impulsive_mass_ratio;
    s += fmt::format("{:<16} {:<11} {:>8.4f} {:>8.3f} {:>8.3f}\n", name, "impulsive", m.impulsive_mass_ratio,
                     m.impulsive_height_ebp_ratio, m.impulsive_height_ibp_ratio);
    for (const auto& c : m.convective) {
      sum += c.mass_ratio;
      s += fmt::format("{:<16} {:<11} {:>8.4f} {:>8.3f} {:>8.3f} {:>4} {:>9.4f}\n", "", "convective",
                       c.mass_ratio, c.height_ebp_ratio, c.height_ibp_ratio, c.mode, c.period);
    }
    s += fmt::format("{:<16} {:<11} {:>8.4f}\n", "", "sum", sum);
  }
  return s;
}

nlohmann::json mode_json(const SloshingMode& m) {
  return {{"n", m.n},
          {"excited", m.excited},
          {"omega_rad_s", m.omega},
          {"period_s", m.period},
          {"wall_coefficient", m.wall_coefficient},
          {"mass_ratio", m.mass_ratio},
          {"height_ebp_ratio", m.height_ebp_ratio},
          {"height_ibp_ratio", m.height_ibp_ratio}};
}

nlohmann::json design_json(const DesignResult& r) {
  nlohmann::json j;
  j["depth_m"] = r.depth;
  j["freeboard_m"] = r.freeboard;
  j["liquid_mass_kg"] = r.liquid_mass;
  j["pga_m_s2"] = r.pga;
  j["sloshing_heights"] = nlohmann::json::array();
  for (const auto& h : r.heights) {
    nlohmann::json e{{"method", h.method},
                     {"source", h.source},
                     {"from_memory", h.from_memory},
                     {"applicable", h.applicable}};
    if (!h.note.empty()) e["note"] = h.note;
    if (h.applicable) {
      e["period_s"] = h.period;
      e["psa_m_s2"] = h.psa;
      e["height_m"] = number_or_null(h.height);
      e["freeboard_margin_m"] = number_or_null(h.freeboard_margin);
      e["exceeds_freeboard"] = !(h.freeboard_margin >= 0.0);
      e["roof_uplift_N"] = number_or_null(h.roof_uplift);
      e["asce7_equivalent_head_m"] = number_or_null(h.equivalent_head);
    }
    j["sloshing_heights"].push_back(e);
  }
  j["forces"] = nlohmann::json::array();
  for (const auto& f : r.forces)
    j["forces"].push_back({{"model", f.model},
                           {"impulsive_shear_N", f.impulsive_shear},
                           {"convective_shear_N", f.convective_shear},
                           {"base_shear_N", f.base_shear},
                           {"moment_ebp_Nm", f.moment_ebp},
                           {"moment_ibp_Nm", f.moment_ibp}});
  j["roof_estimate_note"] =
      "static-head uplift F = rho g R^2 d Phi(f/d) (cylinder) or rho g B d (L/pi)[sqrt(1-s^2) - s acos s] "
      "(box), "
      "first-mode crest d, flat roof at freeboard f (docs/analytic.md §7; order-of-magnitude check, not a "
      "code "
      "value)";
  return j;
}

std::string design_text(const DesignResult& r, const Tank& tank) {
  std::string s =
      fmt::format("# tank {}, depth {} m, freeboard {:.4g} m, liquid mass {:.6g} kg, PGA {:.4g} m/s2\n",
                  tank.spec(), r.depth, r.freeboard, r.liquid_mass, r.pga);
  s += fmt::format("{:<14} {:>9} {:>10} {:>9} {:>9} {:>12}  {}\n", "method", "period_s", "psa_m_s2",
                   "height_m", "margin_m", "roof_uplift_N", "source");
  for (const auto& h : r.heights) {
    if (!h.applicable) {
      s += fmt::format("{:<14} n/a: {}\n", h.method, h.note);
      continue;
    }
    s += fmt::format("{:<14} {:>9.4f} {:>10.4g} {:>9.4f} {:>9.4f} {:>12.4g}  {}{}\n", h.method, h.period,
                     h.psa, h.height, h.freeboard_margin, h.roof_uplift, h.source,
                     h.note.empty() ? "" : " (" + h.note + ")");
  }
  s += fmt::format("\n{:<13} {:>12} {:>12} {:>12} {:>13} {:>13}\n", "model", "Q_imp_N", "Q_conv_N", "Q_N",
                   "M_EBP_Nm", "M_IBP_Nm");
  for (const auto& f : r.forces)
    s += fmt::format("{:<13} {:>12.5g} {:>12.5g} {:>12.5g} {:>13.5g} {:>13.5g}\n", f.model, f.impulsive_shear,
                     f.convective_shear, f.base_shear, f.moment_ebp, f.moment_ibp);
  s += "# Q, M: SRSS of impulsive (m_i PGA) and convective (modal SRSS of m_cn PSA(T_n)); roof uplift: "
       "docs/analytic.md §7\n";
  return s;
}

}  // namespace slosh::analytic
