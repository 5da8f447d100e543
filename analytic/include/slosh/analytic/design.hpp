#pragma once
// Spectrum-based design values (docs/analytic.md §2, §3, §7): maximum sloshing height per method, peak
// base shear and overturning moment (SRSS of impulsive and convective), freeboard check and the
// roof-uplift estimate when the wave exceeds the freeboard.
#include <filesystem>
#include <string>
#include <vector>

#include "slosh/analytic/models.hpp"
#include "slosh/common/tank.hpp"
#include "slosh/common/time_series.hpp"

namespace slosh::analytic {

/// Pseudo-spectral acceleration PSA(T) = w^2 SD (m/s^2) at one damping, from a record (exact: one
/// Nigam-Jennings SDOF per requested period) or from a table (log-log interpolation in period).
class SpectralSource {
 public:
  static SpectralSource from_record(TimeSeries ag_m_s2, double damping, std::string origin);
  /// Rows of one damping; periods strictly increasing after sorting. Throws InputError on bad tables.
  static SpectralSource from_table(std::vector<double> periods, std::vector<double> psa, double damping,
                                   std::string origin);
  /// Reads the CSV `slosh spectrum` writes ('#' lines, then damping,period_s,...,psa_m_s2,...) and keeps
  /// the rows of `damping` (InputError naming the file if that damping is absent or a line is malformed).
  static SpectralSource from_csv(const std::filesystem::path& path, double damping);

  double psa(double period) const;     ///< InputError if outside a table's period range
  double pga() const { return pga_; }  ///< record: peak |a_g|; table: PSA at the shortest period
  double damping() const { return damping_; }
  const std::string& origin() const { return origin_; }
  const std::string& pga_source() const { return pga_source_; }

 private:
  TimeSeries ag_;
  std::vector<double> periods_, psa_;
  double damping_ = 0.005, pga_ = 0.0;
  std::string origin_, pga_source_;
};

struct DesignOptions {
  int modes = 8;            ///< convective modes in the exact SRSS
  double importance = 1.0;  ///< importance factor I (ACI 350.3, API 650 / ASCE 7 I_e)
  double density = 1000.0;  ///< kg/m^3
  void validate() const;
};

/// One method's maximum sloshing height (wave crest above the still level at the wall).
struct SloshingHeight {
  std::string method, source;
  bool from_memory = false, applicable = true;
  std::string note;
  double period = 0.0;            ///< s, period the method uses
  double psa = 0.0;               ///< m/s^2 at that period
  double height = 0.0;            ///< m
  double freeboard_margin = 0.0;  ///< freeboard - height, m (negative: the wave reaches the roof)
  double roof_uplift =
      0.0;  ///< N, docs/analytic.md §7 static-head estimate (0 when the wave stays below the roof)
  double equivalent_head = 0.0;  ///< m, ASCE 7 §15.7.6.1.2 head (height - freeboard)+ [M]
};

/// Peak base shear and moments from a model's masses: SRSS of impulsive (m_i PGA) and convective
/// (SRSS over modes of m_cn PSA(T_n)).
struct ForceEstimate {
  std::string model;
  double impulsive_shear = 0.0, convective_shear = 0.0, base_shear = 0.0;  ///< N
  double moment_ebp = 0.0, moment_ibp = 0.0;                               ///< N m
};

struct DesignResult {
  double depth = 0.0, freeboard = 0.0, liquid_mass = 0.0, pga = 0.0;
  std::vector<SloshingHeight> heights;
  std::vector<ForceEstimate> forces;
};

DesignResult design_values(const Tank& tank, double depth, const SpectralSource& spectrum,
                           const DesignOptions& options);

/// Φ(f/d) of docs/analytic.md §7 for the cylinder: roof force F = rho g R^2 d Φ for the first-mode crest d
/// and a flat roof at freeboard f (adaptive quadrature). Φ(0) = 0.812.
double cylinder_roof_phi(double f_over_d);

/// Static-head uplift force (N) on a flat roof at freeboard f (m) for first-mode crest height d (m), §7.
double roof_uplift_force(const Tank& tank, double crest, double freeboard, double density = 1000.0);

}  // namespace slosh::analytic
