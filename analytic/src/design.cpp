// Spectrum-based design values: sloshing heights per method, SRSS base shear / moment, freeboard and
// roof uplift (docs/analytic.md §2.2, §2.3, §3, §7).
#include <algorithm>
#include <cmath>
#include <limits>

#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_bessel.h>

#include "slosh/analytic/design.hpp"
#include "slosh/analytic/modal.hpp"
#include "slosh/common/error.hpp"

namespace slosh::analytic {

void DesignOptions::validate() const {
  if (modes < 1 || modes > 10000)
    throw InputError(fmt::format("modes = {}: must be between 1 and 10000", modes));
  if (!(importance > 0.0)) throw InputError(fmt::format("importance factor {} must be positive", importance));
  if (!(density > 0.0)) throw InputError(fmt::format("density {} must be positive", density));
}

namespace {

double cyl_phi_integrand(double xi, void* p) {
  const double s = *static_cast<double*>(p);
  const double lam = 1.8411837813406593;  // first zero of J1'
  const double a = gsl_sf_bessel_J1(lam * xi) / gsl_sf_bessel_J1(lam);
  if (a <= s) return 0.0;
  const double th = std::acos(s / a);
  return xi * 2.0 * (a * std::sin(th) - s * th);  // integral over theta of (a cos(theta) - s)+
}

SloshingHeight method(const char* name, const char* source, bool from_memory) {
  SloshingHeight h;
  h.method = name;
  h.source = source;
  h.from_memory = from_memory;
  return h;
}

SloshingHeight not_applicable(SloshingHeight h, const char* why) {
  h.applicable = false;
  h.note = why;
  return h;
}

// Housner's nonlinear-looking form (§3.1) with A1 = SD(T1) = PSA/w^2; also ACI 350.3-20 7.1b/d.
double housner_dmax(double coef, double l, double kh_l, double w2, double a1_theta_coef, double A1) {
  const double theta = a1_theta_coef * (A1 / l) * std::tanh(kh_l);
  const double den = kGravity / (w2 * theta * l) - 1.0;
  return den > 0.0 ? coef * l / std::tanh(kh_l) / den : std::numeric_limits<double>::infinity();
}

// Exact modal SRSS, exact first mode and EN 1998-4 0.84 R Se/g.
std::vector<SloshingHeight> exact_heights(const Tank& tank, double depth, const SpectralSource& sp,
                                          const DesignOptions& opt) {
  std::vector<SloshingHeight> out;
  const bool box = tank.is_box();
  const double half = tank.half_extent_x();
  const auto modes = sloshing_modes(tank, depth, opt.modes);
  {  // exact modal SRSS and first mode (docs/analytic.md §2.2 / §2.3)
    auto h = method("exact_srss", "exact modal SRSS, docs/analytic.md §2.2/§2.3", false);
    auto h1 =
        method("exact_mode1",
               "exact first mode (0.811 L/2 or 0.837 R) x PSA(T1)/g, docs/analytic.md §2.2/§2.3", false);
    double s2 = 0.0;
    for (const auto& m : modes) s2 += std::pow(half * m.wall_coefficient * sp.psa(m.period) / kGravity, 2);
    h.period = h1.period = modes[0].period;
    h.psa = h1.psa = sp.psa(modes[0].period);
    h.height = std::sqrt(s2);
    h1.height = half * modes[0].wall_coefficient * h1.psa / kGravity;
    out.push_back(h);
    out.push_back(h1);
  }
  {
    auto h =
        method("en1998_4",
               "EN 1998-4:2006 A.2: d_max = 0.84 R Se(T_c1)/g, as quoted in docs/analytic.md §3.3", true);
    if (box) {
      out.push_back(
          not_applicable(h, "0.84 R Se/g is the circular-tank clause; see exact_mode1 for the box"));
    } else {
      h.period = modes[0].period;
      h.psa = sp.psa(h.period);
      h.height = 0.84 * tank.radius * h.psa / kGravity;
      out.push_back(h);
    }
  }
  return out;
}

// Housner (1963), ACI 350.3-06/-20, ASCE 7 and API 650 (all [M], docs/analytic.md §3).
void code_heights(const Tank& tank, double depth, const SpectralSource& sp, const DesignOptions& opt,
                  std::vector<SloshingHeight>& out) {
  const bool box = tank.is_box();
  const double half = tank.half_extent_x(), L = 2.0 * half, I = opt.importance;
  const auto hous = mechanical_model("housner1963", tank, depth);
  {
    auto h = method("housner1963",
                    "Housner (1963) d_max with A1 = SD(T1), as quoted in docs/analytic.md §3.1", true);
    const double T = hous.convective[0].period, w2 = std::pow(2.0 * kPi / T, 2);
    h.period = T;
    h.psa = sp.psa(T);
    h.height = box ? housner_dmax(0.527, half, 1.58 * depth / half, w2, 1.58, h.psa / w2)
                   : housner_dmax(0.408, half, 1.84 * depth / half, w2, 1.534, h.psa / w2);
    if (!std::isfinite(h.height))
      h.note = "denominator g/(w^2 theta_h l) - 1 <= 0: outside the formula's range";
    out.push_back(h);
  }
  const auto acim = mechanical_model("aci350_3", tank, depth);
  const double Tc = acim.convective[0].period, Sac = sp.psa(Tc) / kGravity, wc2 = std::pow(2.0 * kPi / Tc, 2);
  {
    auto h = method("aci350_3_06",
                    "ACI 350.3-06 §7.1 d_max = (L/2 or D/2) C_c I, as quoted in docs/analytic.md §3.2", true);
    h.period = Tc;
    h.psa = Sac * kGravity;
    h.height = 0.5 * L * Sac * I;
    h.note = "C_c taken as PSA(T_c, damping)/g of the given spectrum";
    out.push_back(h);
  }
  {
    auto h = method("aci350_3_20", "ACI 350.3-20 Eq. 7.1b/7.1d, as quoted in docs/analytic.md §3.2", true);
    h.period = Tc;
    h.psa = Sac * kGravity;
    const double c = box ? 0.264 : 0.204, k = box ? 3.16 : 3.68;
    const double den = (2.0 * kGravity / (wc2 * Sac * L) - 1.0) * std::tanh(k * depth / L);
    h.height = den > 0.0 ? c * L * I / den : std::numeric_limits<double>::infinity();
    if (!(den > 0.0)) h.note = "denominator <= 0: outside the formula's range";
    out.push_back(h);
  }
  const auto apim = mechanical_model("api650", tank, depth);
  for (const char* nm : {"asce7", "api650"}) {
    const bool asce = std::string(nm) == "asce7";
    auto h = method(
        nm,
        asce ? "ASCE 7-16/-22 Eq. 15.7-13 delta_s = 0.42 D I_e S_ac, as quoted in docs/analytic.md §3.4"
             : "API 650 (12th ed.) E.7.2 delta_s = 0.42 D A_f, as quoted in docs/analytic.md §3.4",
        true);
    if (box) {
      out.push_back(not_applicable(h, "quoted for cylindrical tanks only"));
      continue;
    }
    h.period = apim.convective[0].period;  // T_c = 1.8 K_s sqrt(D)
    h.psa = sp.psa(h.period);
    h.height = 0.42 * L * I * h.psa / kGravity;
    h.note = "S_ac (A_f) taken as I PSA(T_c, damping)/g of the given spectrum";
    out.push_back(h);
  }
}

std::vector<SloshingHeight> sloshing_heights(const Tank& tank, double depth, const SpectralSource& sp,
                                             const DesignOptions& opt) {
  auto out = exact_heights(tank, depth, sp, opt);
  code_heights(tank, depth, sp, opt, out);
  return out;
}

ForceEstimate forces_of(const MechanicalModel& m, double mass, double depth, const SpectralSource& sp) {
  ForceEstimate f;
  f.model = m.name;
  const double pga = sp.pga();
  double qc2 = 0.0, me2 = 0.0, mi2 = 0.0;
  for (const auto& c : m.convective) {
    const double q = mass * c.mass_ratio * sp.psa(c.period);
    qc2 += q * q;
    me2 += std::pow(q * c.height_ebp_ratio * depth, 2);
    mi2 += std::pow(q * c.height_ibp_ratio * depth, 2);
  }
  f.impulsive_shear = mass * m.impulsive_mass_ratio * pga;
  f.convective_shear = std::sqrt(qc2);
  f.base_shear = std::hypot(f.impulsive_shear, f.convective_shear);
  f.moment_ebp = std::sqrt(std::pow(f.impulsive_shear * m.impulsive_height_ebp_ratio * depth, 2) + me2);
  f.moment_ibp = std::sqrt(std::pow(f.impulsive_shear * m.impulsive_height_ibp_ratio * depth, 2) + mi2);
  return f;
}

}  // namespace

double cylinder_roof_phi(double s) {
  if (!(s >= 0.0)) throw InputError(fmt::format("f/d = {} must be non-negative", s));
  if (s >= 1.0) return 0.0;
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(200);
  gsl_function F{&cyl_phi_integrand, &s};
  double result = 0.0, err = 0.0;
  gsl_integration_qags(&F, 0.0, 1.0, 1e-12, 1e-10, 200, w, &result, &err);
  gsl_integration_workspace_free(w);
  return result;
}

double roof_uplift_force(const Tank& tank, double crest, double freeboard, double density) {
  if (!(crest > freeboard) || !std::isfinite(crest)) return 0.0;
  const double s = std::max(0.0, freeboard) / crest;
  if (tank.is_box()) {
    // F/B = rho g d (L/pi) [sqrt(1 - s^2) - s arccos s], eta = d sin(pi x/L) (docs/analytic.md §7)
    return density * kGravity * crest * tank.length / kPi * (std::sqrt(1.0 - s * s) - s * std::acos(s)) *
           tank.width;
  }
  return density * kGravity * tank.radius * tank.radius * crest * cylinder_roof_phi(s);
}

DesignResult design_values(const Tank& tank, double depth, const SpectralSource& sp,
                           const DesignOptions& opt) {
  opt.validate();
  tank.validate();
  tank.validate_fill(depth);
  DesignResult r;
  r.depth = depth;
  r.freeboard = tank.height - depth;
  r.liquid_mass = tank.liquid_mass(depth, opt.density);
  r.pga = sp.pga();
  r.heights = sloshing_heights(tank, depth, sp, opt);
  for (auto& h : r.heights) {
    if (!h.applicable) continue;
    h.freeboard_margin = r.freeboard - h.height;
    h.equivalent_head = std::max(0.0, h.height - r.freeboard);
    h.roof_uplift = roof_uplift_force(tank, h.height, r.freeboard, opt.density);
  }
  for (const auto& m : all_models(tank, depth, opt.modes))
    if (m.applicable) r.forces.push_back(forces_of(m, r.liquid_mass, depth, sp));
  return r;
}

}  // namespace slosh::analytic
