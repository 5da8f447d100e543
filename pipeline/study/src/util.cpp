// Shared helpers of the stages: the cases of a study, the paper's numbers, resolution notes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "stages.hpp"

namespace slosh::pipeline::detail {

std::vector<StudyCase> study_cases(const Study& s) {
  std::vector<StudyCase> out;
  for (const auto& t : s.tanks)
    for (double f : s.case_fills)
      for (const auto& m : s.motions) out.push_back({t.name, m.name, f, fill_percent(t.tank, f)});
  return out;
}

namespace {
bool is_rect(const std::string& label) { return label.find("rect") != std::string::npos || label == "box"; }
bool is_circ(const std::string& label) {
  return label.find("circ") != std::string::npos || label.find("cyl") == 0;
}
int motion_index(const std::string& m) {
  const std::vector<std::string> names = {"northridge", "kobe", "ston", "banjaluka"};
  for (std::size_t i = 0; i < names.size(); ++i)
    if (m == names[i]) return static_cast<int>(i);
  return -1;
}
}  // namespace

// docs/study.md §6 Table 1 (correlation, 67 %).
double paper_table1(const std::string& tank, const std::string& motion) {
  const double rect[] = {0.7517, 0.8232, 0.8118, 0.8199};
  const double circ[] = {0.3919, 0.5674, 0.6144, 0.6577};
  const int i = motion_index(motion);
  if (i < 0) return kNaN;
  if (is_rect(tank)) return rect[i];
  if (is_circ(tank)) return circ[i];
  return kNaN;
}

// docs/study.md §6 Table 2 (fundamental sloshing period, s).
double paper_table2(const std::string& tank, const std::string& pct) {
  const std::vector<std::string> pcts = {"33", "67", "85", "95"};
  const double rect[] = {2.218, 1.997, 1.978, 1.974};
  const double circ[] = {2.205, 1.981, 1.961, 1.957};
  for (std::size_t i = 0; i < pcts.size(); ++i)
    if (pct == pcts[i]) return is_rect(tank) ? rect[i] : is_circ(tank) ? circ[i] : kNaN;
  return kNaN;
}

// docs/study.md §6 Table 3 (max wall amplitude m, max roof force kN).
PaperT3 paper_table3(const std::string& tank, const std::string& pct, const std::string& motion) {
  const int i = motion_index(motion);
  if (i < 0 || (pct != "67" && pct != "95") || !(is_rect(tank) || is_circ(tank))) return {};
  const double amp67_r[] = {0.85, 0.51, 0.41, 0.18}, amp67_c[] = {0.86, 0.64, 0.55, 0.22};
  const double roof67_r[] = {16.22, 0, 0, 0}, roof67_c[] = {25.09, 0, 0, 0};
  const double roof95_r[] = {177.31, 107.16, 101.58, 18.47}, roof95_c[] = {207.69, 171.87, 150.79, 22.26};
  const bool r = is_rect(tank);
  if (pct == "67") return {r ? amp67_r[i] : amp67_c[i], r ? roof67_r[i] : roof67_c[i], true};
  return {0.15, r ? roof95_r[i] : roof95_c[i], true};
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "—";
  return fmt::format("{:.{}f}", v, digits);
}

std::string resolution_notes(const Study& s) {
  const auto& v = s.solver;
  const auto& sc = s.solver.config;
  const double h = sc.coefh * std::sqrt(static_cast<double>(sc.dim)) * sc.dx;
  std::string n = fmt::format(
      "SPH: {}D, dx = {} m (paper 0.05 m), {} formulation, h = {:.3f} m, window {} s starting {}; "
      "alpha = {}, delta-SPH {}. ",
      sc.dim, sc.dx, sc.formulation, h,
      v.window > 0 ? fmt::format("{}", v.window) : std::string("= whole record"),
      v.window_start == "auto" ? std::string("1 s before 5 % Arias intensity")
                               : v.window_start + " s into the record",
      sc.alpha, sc.delta > 0 ? fmt::format("delta = {}", sc.delta) : std::string("off"));
  if (sc.dx > 0.05 + 1e-12) {
    const double freeboard = 0.15;
    n += fmt::format(
        "Cannot resolve: features smaller than about 2h = {:.2f} m - the 0.15 m freeboard at 95 % fill is "
        "{:.1f} particle spacings, so roof impact is coarse and its force is an estimate; thin jets and "
        "breaking crests; wave amplitudes below about dx/2 = {:.3f} m. ",
        2 * h, freeboard / sc.dx, sc.dx / 2);
    // The paper's terms damp more at coarser dx; the accurate formulation's damping is small and measured
    // by the free decay below (docs/solver.md section 8).
    n += sc.formulation == "paper"
             ? "Numerical damping grows with dx (artificial viscosity acts like nu ~ alpha h c0 / 10, "
               "docs/solver.md section 1): expect lower SPH peaks and a faster decay than the analytic model "
               "(0.5 % damping)."
             : "Numerical damping is small on this formulation but not zero: the damping check "
               "(periods.damping_check) measures it.";
  }
  return n;
}

std::string containment_limit(double outside_max) {
  if (!(outside_max > 0)) return "";
  return fmt::format(
      "{:.0f} liquid particles beyond the tank's inner surface at times (the largest count over the run, "
      "health.csv): the flow was not contained there",
      outside_max);
}

std::string resolution_limit(double freeboard, double h, double dx) {
  if (freeboard >= 2 * h) return "";
  return fmt::format("not resolved at dx = {} m: 2h = {:.3f} m > freeboard {:.3f} m", dx, 2 * h, freeboard);
}

}  // namespace slosh::pipeline::detail
