#pragma once
// Equivalent mechanical models (impulsive mass + convective masses on springs), docs/analytic.md §2 and §3:
// the exact rigid-tank series beside the code formulas, each named after its source.
//   "exact"        docs/analytic.md §2.2 / §2.3 (Veletsos 1984; EN 1998-4 A.2), all requested modes
//   "housner1963"  Housner (1963) BSSA 53:381-387 / TID-7024 ch. 6, as quoted in docs/analytic.md §3.1 [M]
//   "aci350_3"     ACI 350.3-06/-20 §9 equations, as quoted in docs/analytic.md §3.2 [M]
//   "en1998_4"     EN 1998-4:2006 Annex A.2 (circular) / A.4 (rectangular): exact impulsive + first
//                  convective mode, as quoted in docs/analytic.md §3.3 [M for the clause text]
//   "api650"       API 650 Annex E / ASCE 7 §15.7.6, circular tanks only, as quoted in docs/analytic.md §3.4
//   [M]
// Masses are fractions of the liquid mass, heights fractions of the liquid depth.
#include <string>
#include <string_view>
#include <vector>

#include "slosh/common/tank.hpp"

namespace slosh::analytic {

struct ConvectiveMass {
  int mode = 1;             ///< physical mode index (box: n of k_n = n pi/L, odd; cylinder: n-th zero of J1')
  double period = 0.0;      ///< s
  double mass_ratio = 0.0;  ///< m_cn / m
  double height_ebp_ratio = 0.0;  ///< h_cn / H
  double height_ibp_ratio = 0.0;  ///< h'_cn / H
};

struct MechanicalModel {
  std::string name;    ///< "exact", "housner1963", "aci350_3", "en1998_4", "api650"
  std::string source;  ///< citation, with "as quoted in docs/analytic.md §x" where from memory
  bool from_memory =
      false;               ///< docs/analytic.md marks the formulas [M] (not checked against the printed text)
  bool applicable = true;  ///< false where the source does not cover this tank shape (then masses are 0)
  std::string note;
  double impulsive_mass_ratio = 0.0, impulsive_height_ebp_ratio = 0.0, impulsive_height_ibp_ratio = 0.0;
  std::vector<ConvectiveMass> convective;
};

/// Names accepted by mechanical_model(), in output order.
const std::vector<std::string>& model_names();

/// One model by name (InputError for an unknown name). n_modes only affects "exact".
MechanicalModel mechanical_model(std::string_view name, const Tank& tank, double depth, int n_modes = 8);

/// Every model of model_names().
std::vector<MechanicalModel> all_models(const Tank& tank, double depth, int n_modes = 8);

}  // namespace slosh::analytic
