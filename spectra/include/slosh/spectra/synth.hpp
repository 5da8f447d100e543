#pragma once
// Stochastic point-source synthetic motions (Boore 2003, PAGEOPH 160:635-676; docs/spectra.md "Synthetic
// motions"): Saragoni-Hart windowed Gaussian white noise -> FFT -> normalised to unit mean-square
// amplitude -> times the target Fourier amplitude A(f) -> inverse FFT. The window starts at t = 4 s
// (a quiet lead that holds the precursor of the zero-phase spectral shaping).
#include <cstdint>
#include <string>

#include "slosh/common/time_series.hpp"
#include "slosh/spectra/record.hpp"

namespace slosh::spectra {

struct SynthParams {
  double magnitude = 6.7;          ///< moment magnitude M
  double distance_km = 10.0;       ///< hypocentral distance R, km (0 < R <= 70: G(R) = 1/R)
  double stress_drop_bar = 100.0;  ///< Brune stress parameter, bar
  double kappa = 0.04;             ///< kappa_0, s
  std::uint64_t seed = 1;  ///< std::mt19937_64 seed; Box-Muller normals (identical on any libstdc++/libc++)
  double dt = 0.01;        ///< s
  double duration = 0.0;   ///< s; 0 = default_duration()
  void validate() const;   ///< throws InputError naming the parameter

  double seismic_moment() const;    ///< M0, dyne-cm: log10 M0 = 1.5 M + 16.05
  double corner_frequency() const;  ///< f0 = 4.906e6 beta (dsigma / M0)^(1/3), Hz
  double source_duration() const;   ///< Td = 1/f0 + 0.05 R, s
  double window_length() const;     ///< t_eta = 2 Td, s
  double default_duration() const;  ///< max(4 s lead + 2 t_eta, 20 s)
  /// Target Fourier amplitude of acceleration at f (Hz), in m/s (Boore's cm/s times 0.01).
  double target_fas(double f) const;
};

/// The synthetic acceleration (m/s^2), deterministic for the parameters and seed.
TimeSeries synthesize(const SynthParams& p);

/// Header metadata for write_motion_csv: synthetic = true and every parameter.
MotionFileMeta synth_meta(const SynthParams& p);

}  // namespace slosh::spectra
