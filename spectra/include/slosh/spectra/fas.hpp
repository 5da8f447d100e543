#pragma once
// Fourier amplitude spectrum (FFTW) and Konno & Ohmachi (1998, BSSA 88(1):228-241) log-window smoothing.
#include <vector>

#include "slosh/common/time_series.hpp"

namespace slosh::spectra {

/// |X(f)| with X = dt * DFT (approximates the continuous Fourier transform), f_k = k/(N dt), k = 0..N/2.
/// For acceleration in m/s^2 the amplitude is in m/s.
struct FourierSpectrum {
  std::vector<double> freq;  ///< Hz
  std::vector<double> amp;
};
FourierSpectrum fourier_amplitude(const TimeSeries& ts);

/// Konno-Ohmachi smoothing at centre frequencies `fc`: W = [sin(b log10(f/fc)) / (b log10(f/fc))]^4,
/// S(fc) = sum W A / sum W over f > 0 (bins with |b log10(f/fc)| > 20 pi, where W < 7e-8, are skipped).
/// b = 40 is the usual bandwidth coefficient. f must be ascending.
std::vector<double> konno_ohmachi(const std::vector<double>& f, const std::vector<double>& amp, double b,
                                  const std::vector<double>& fc);

}  // namespace slosh::spectra
