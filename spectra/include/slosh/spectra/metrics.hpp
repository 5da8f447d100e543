#pragma once
// Intensity measures of an acceleration record (docs/spectra.md "What this component does", 3).
#include <string>

#include "slosh/common/time_series.hpp"

namespace slosh::spectra {

/// All SI (m, s). Velocity and displacement are the trapezoidal integrals of the acceleration as given,
/// from rest, with NO baseline correction (process the record first if it needs one); PGV/PGD of an
/// uncorrected record can therefore be inflated by drift.
struct RecordMetrics {
  std::size_t npts = 0;
  double dt = 0, duration = 0;
  double pga = 0, pga_time = 0;   ///< m/s^2, s
  double pgv = 0, pgv_time = 0;   ///< m/s
  double pgd = 0, pgd_time = 0;   ///< m
  double arias = 0;               ///< Arias (1970) intensity pi/(2g) int a^2 dt, m/s
  double d5_75 = 0, d5_95 = 0;    ///< significant durations (Husid 5-75 %, 5-95 %), s
  double cav = 0;                 ///< cumulative absolute velocity int |a| dt, m/s
  double housner = 0;             ///< Housner (1952) intensity int_{0.1}^{2.5} PSV(T, 5 %) dT, m
  double predominant_period = 0;  ///< T at the peak of the 5 % PSA (0.02-10 s), s
  double mean_period = 0;         ///< Rathje et al. (1998) Tm = sum(C^2/f)/sum(C^2), 0.25-20 Hz, s
  std::string baseline_note =
      "velocity and displacement by trapezoidal integration from rest, no baseline correction";
};

RecordMetrics record_metrics(const TimeSeries& accel_si);

/// Time (s, on the record's own clock, t0 included) at which the Husid curve (trapezoidal cumulative a^2,
/// normalised) first reaches `fraction` in [0, 1], linear between samples: 0.05 and 0.95 bound the
/// strong-motion window of the 5-95 % significant duration. InputError on fewer than 2 samples.
double arias_time(const TimeSeries& accel, double fraction);

}  // namespace slosh::spectra
