// Equivalent mechanical models: exact series and the code formulas quoted in docs/analytic.md §3.
#include <cmath>

#include "slosh/analytic/modal.hpp"
#include "slosh/analytic/models.hpp"
#include "slosh/common/error.hpp"

namespace slosh::analytic {
namespace {

// 1 - (cosh x - beta)/(x sinh x): the convective height shape shared by every source (§2, §3).
double conv_height(double x, double beta) { return 1.0 - (1.0 / std::tanh(x) - beta / std::sinh(x)) / x; }

MechanicalModel exact(const Tank& tank, double depth, int n_modes) {
  MechanicalModel m;
  m.name = "exact";
  m.source = "exact rigid-tank potential flow, docs/analytic.md §2.2/§2.3 (Veletsos 1984; EN 1998-4 A.2)";
  const auto ip = impulsive_properties(tank, depth);
  m.impulsive_mass_ratio = ip.mass_ratio;
  m.impulsive_height_ebp_ratio = ip.height_ebp_ratio;
  m.impulsive_height_ibp_ratio = ip.height_ibp_ratio;
  for (const auto& md : sloshing_modes(tank, depth, n_modes))
    m.convective.push_back({md.n, md.period, md.mass_ratio, md.height_ebp_ratio, md.height_ibp_ratio});
  return m;
}

// Housner (1963), docs/analytic.md §3.1: l = L/2 (box) or R (cylinder), h = depth.
MechanicalModel housner(const Tank& tank, double h) {
  MechanicalModel m;
  m.name = "housner1963";
  m.source = "Housner (1963) BSSA 53:381-387, TID-7024 ch. 6, as quoted in docs/analytic.md §3.1";
  m.from_memory = true;
  const double l = tank.half_extent_x(), s3 = std::sqrt(3.0) * l / h;
  m.impulsive_mass_ratio = std::tanh(s3) / s3;
  m.impulsive_height_ebp_ratio = 3.0 / 8.0;
  m.impulsive_height_ibp_ratio = (4.0 / m.impulsive_mass_ratio - 1.0) / 8.0;
  ConvectiveMass c;
  if (tank.is_box()) {
    const double a = std::sqrt(2.5);  // sqrt(5/2)
    c.mass_ratio = (a / 3.0) * (l / h) * std::tanh(a * h / l);
    c.period = 2.0 * kPi / std::sqrt(kGravity / l * a * std::tanh(a * h / l));
    c.height_ebp_ratio = conv_height(a * h / l, 1.0);
    c.height_ibp_ratio = conv_height(a * h / l, 2.0);
  } else {
    const double a = std::sqrt(27.0 / 8.0);  // 1.837
    c.mass_ratio = 0.25 * a * (l / h) * std::tanh(a * h / l);
    c.period = 2.0 * kPi / std::sqrt(kGravity / l * a * std::tanh(a * h / l));
    c.height_ebp_ratio = conv_height(1.84 * h / l, 1.0);  // "h1 formula as above with 1.84"
    c.height_ibp_ratio = conv_height(1.84 * h / l, 2.0);
  }
  m.convective.push_back(c);
  return m;
}

// ACI 350.3, docs/analytic.md §3.2 (box: L; cylinder: D with 0.230, 3.68 and the IBP constant 1.937).
MechanicalModel aci(const Tank& tank, double h) {
  MechanicalModel m;
  m.name = "aci350_3";
  m.source = "ACI 350.3-06/-20 (rigid tank equations), as quoted in docs/analytic.md §3.2";
  m.from_memory = true;
  const bool box = tank.is_box();
  const double L = box ? tank.length : 2.0 * tank.radius, r = L / h;
  const double cm = box ? 0.264 : 0.230, ck = box ? 3.16 : 3.68, bi = box ? 2.01 : 1.937;
  m.impulsive_mass_ratio = std::tanh(0.866 * r) / (0.866 * r);
  m.impulsive_height_ebp_ratio = r < 1.333 ? 0.5 - 0.09375 * r : 0.375;
  m.impulsive_height_ibp_ratio = r < 0.75 ? 0.45 : 0.866 * r / (2.0 * std::tanh(0.866 * r)) - 0.125;
  ConvectiveMass c;
  c.mass_ratio = cm * r * std::tanh(ck / r);
  const double lam = std::sqrt(ck * kGravity * std::tanh(ck / r));
  c.period = 2.0 * kPi * std::sqrt(L) / lam;  // T_c = 2 pi sqrt(L) / lambda
  c.height_ebp_ratio = conv_height(ck / r, 1.0);
  c.height_ibp_ratio = conv_height(ck / r, bi);
  m.convective.push_back(c);
  return m;
}

MechanicalModel en1998(const Tank& tank, double depth) {
  MechanicalModel m = exact(tank, depth, 1);
  m.name = "en1998_4";
  m.from_memory = true;
  m.source = tank.is_box()
                 ? "EN 1998-4:2006 A.4 (rigid rectangular, first convective mode), as quoted in "
                   "docs/analytic.md §3.3"
                 : "EN 1998-4:2006 A.2 (rigid circular = Veletsos exact, first convective mode), as quoted "
                   "in docs/analytic.md §3.3";
  m.note =
      "exact impulsive series and the first convective mode only (the masses do not add up to 1); the "
      "simplified Malhotra procedure of A.3.2.2 is not given in docs/analytic.md and is not implemented";
  return m;
}

// API 650 Annex E / ASCE 7 §15.7.6, docs/analytic.md §3.4 (circular only).
MechanicalModel api(const Tank& tank, double h) {
  MechanicalModel m;
  m.name = "api650";
  m.source = "API 650 Annex E / ASCE 7 §15.7.6, as quoted in docs/analytic.md §3.4";
  m.from_memory = true;
  if (tank.is_box()) {
    m.applicable = false;
    m.note = "API 650 / ASCE 7 tank formulas are for vertical cylindrical tanks only";
    return m;
  }
  const double D = 2.0 * tank.radius, r = D / h;
  const bool broad = r >= 1.333;
  m.impulsive_mass_ratio = broad ? std::tanh(0.866 * r) / (0.866 * r) : 1.0 - 0.218 * r;
  m.impulsive_height_ebp_ratio = broad ? 0.375 : 0.5 - 0.094 * r;
  m.impulsive_height_ibp_ratio =
      broad ? 0.375 * (1.0 + 1.333 * ((0.866 * r) / std::tanh(0.866 * r) - 1.0)) : 0.5 + 0.06 * r;
  ConvectiveMass c;
  c.mass_ratio = 0.230 * r * std::tanh(3.67 / r);
  const double ks = 0.578 / std::sqrt(std::tanh(3.68 / r));
  c.period = 1.8 * ks * std::sqrt(D);  // T_c = 1.8 K_s sqrt(D), SI
  c.height_ebp_ratio = conv_height(3.67 / r, 1.0);
  c.height_ibp_ratio = conv_height(3.67 / r, 1.937);
  m.convective.push_back(c);
  return m;
}

}  // namespace

const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names{"exact", "housner1963", "aci350_3", "en1998_4", "api650"};
  return names;
}

MechanicalModel mechanical_model(std::string_view name, const Tank& tank, double depth, int n_modes) {
  tank.validate();
  tank.validate_fill(depth);
  if (name == "exact") return exact(tank, depth, n_modes);
  if (name == "housner1963") return housner(tank, depth);
  if (name == "aci350_3") return aci(tank, depth);
  if (name == "en1998_4") return en1998(tank, depth);
  if (name == "api650") return api(tank, depth);
  throw InputError(
      fmt::format("unknown mechanical model '{}' (exact, housner1963, aci350_3, en1998_4, api650)", name));
}

std::vector<MechanicalModel> all_models(const Tank& tank, double depth, int n_modes) {
  std::vector<MechanicalModel> out;
  for (const auto& n : model_names()) out.push_back(mechanical_model(n, tank, depth, n_modes));
  return out;
}

}  // namespace slosh::analytic
