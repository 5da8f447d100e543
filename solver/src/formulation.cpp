// The named formulations (config_fields.hpp, docs/solver.md section 8). Each is a list of field settings
// applied where no option or study key gives the field explicitly.
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/solver/config_fields.hpp"

namespace slosh::solver {

namespace {

/// The accurate formulation's h: the paper's coefh 0.92 in 3D (h = 1.59 dx, about 135 neighbours), and the
/// same h / dx in 2D (coefh 1.13 there; the paper's 0.92 is h = 1.30 dx in 2D). Measured on a 2D resonant
/// pulse in the study's box (docs/solver.md section 8): Wendland C2 at h = 1.30 dx leaves the first-mode
/// period 3.6-4.0 % short at every L/dx from 15 to 60; at 1.59 dx it is within 0.3 % at L/dx 30 and 60. In
/// 3D the simple cubic lattice is linearly stable under compression only for 1.39-1.462 dx (Morris 1996,
/// J. Comput. Phys. 125:1; test_packing.cpp), so a tank at rest never settles at 1.59 dx; but at 1.46 dx the
/// 3D pulse's period is -2.5 % at L/dx 30 and -3.1 % at L/dx 20 (1.59 dx: -0.05 % and +0.6 %), so h stays.
constexpr double kCoefh3 = 0.92;

}  // namespace

std::vector<FormulationSetting> formulation_settings(std::string_view name, int dim) {
  if (name == "paper") return {};
  if (name != "accurate")
    throw InputError(fmt::format("formulation: unknown formulation '{}' (paper, accurate)", name));
  const double h_dx = kCoefh3 * std::sqrt(3.0);  // h = coefh sqrt(dim) dx
  const double coefh = dim == 3 ? kCoefh3 : h_dx / std::sqrt(static_cast<double>(dim));
  return {
      {"kernel", "wendland-c2"},
      {"coefh", fmt::format("{:.17g}", coefh)},
      // c0 = 15 sqrt(gD): hydrostatic density variation gD/c0^2 = 0.44 %; a sloshing speed of 0.1 c0 (6.6
      // m/s at D = 2 m) adds 1 % (Monaghan 1994).
      {"coefsound", "15"},
      // 3D: the relaxed packing, on which alpha = 0.01 doubles the first mode's damping (0.037 against
      // 0.025 at L/dx 15) and 0.0025 meets the pulse, harmonic, rest and Kobe targets (docs/solver.md section
      // 8, "The relaxed packing at a smaller alpha"). 2D starts from the lattice (its relaxation does not
      // converge), where 0.01 meets the L/dx 60 bounds.
      {"alpha", dim == 3 ? "0.0025" : "0.01"},
      {"viscosity_wall_factor", "0"},  // free slip
      {"delta", "0.1"},
      {"density_diffusion", "fourtakas"},
      {"shepard_every", "0"},
      {"xsph", "0"},
      {"boundary", "adami"},
      // Layer k lies (k + 1/2) dx behind the wall surface: the layers liquid on the surface reaches within
      // 2h, 3 at h = 1.59 dx. A fourth (3.5 dx) is within 2h only of liquid 0.32 dx past the surface.
      {"boundary_layers", fmt::format("{}", static_cast<int>(std::ceil(2.0 * h_dx - 0.5 - 1e-9)))},
      // Liquid pressed against a wall by the frame's acceleration at the contact line, where its pressure is
      // small, crosses the wall surface without it. 64: of 1, 4, 16, 32 and 64 the smallest that kept Kobe
      // at 0.6 g inside in 2D and 3D (16 did; 4 did in 2D only) and the thin layers under the roof impact at
      // 95 % fill (dx 0.1 m: up to 5 particles out at 16, 1 at 32); the pulse's period as without it, its
      // damping about 0.1 % of critical higher at L/dx 15 (docs/solver.md section 8).
      {"wall_impedance", "64"},
      // The side walls carry the liquid's own pressure term only where the liquid stands beside them: as
      // published they hold a resting box's liquid down by 1.2 % of its weight at the contact line, and a
      // relaxed packing does not converge (walls.cpp; docs/solver.md section 8, "The contact line").
      {"wall_occupancy", "liquid"},
      // A still 3D tank started from the lattice moves at 0.022-0.037 sqrt(gD) (its surface and contact
      // lines are out of balance at this h); relaxed, below 1e-3 (relax.cpp).
      {"packing", dim == 3 ? "relaxed" : "lattice"},
  };
}

void set_field_text(const ConfigField& f, SimulationConfig& c, const std::string& text) {
  const auto bad = [&] { return InputError(fmt::format("{}: '{}' is not a valid value", f.name, text)); };
  std::visit(
      [&](auto mem) {
        using T = std::remove_reference_t<decltype(c.*mem)>;
        char* end = nullptr;
        if constexpr (std::is_same_v<T, double>) {
          c.*mem = std::strtod(text.c_str(), &end);
          if (text.empty() || *end != '\0') throw bad();
        } else if constexpr (std::is_same_v<T, int>) {
          const long v = std::strtol(text.c_str(), &end, 10);
          if (text.empty() || *end != '\0' || v < -(1L << 30) || v > (1L << 30)) throw bad();
          c.*mem = static_cast<int>(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          c.*mem = text;
        } else {
          throw InputError(fmt::format("{}: cannot be set from text here", f.name));
        }
      },
      f.member);
}

}  // namespace slosh::solver
