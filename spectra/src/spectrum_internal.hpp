#pragma once
// Internal pieces of the spectrum implementation shared by spectrum.cpp, spectrum_fft.cpp, rotd.cpp.
#include <cstddef>
#include <vector>

#include "fft_util.hpp"
#include "slosh/common/time_series.hpp"
#include "slosh/spectra/spectrum.hpp"

namespace slosh::spectra::detail {

constexpr int kLanes = 16;

struct LaneCoeffs {
  double a11[kLanes], a12[kLanes], a21[kLanes], a22[kLanes];
  double b11[kLanes], b12[kLanes], b21[kLanes], b22[kLanes];
  double w2[kLanes], c2zw[kLanes];
};
struct LanePeaks {
  double sd[kLanes], sv[kLanes], sa[kLanes];
};

struct Oscillator {
  double damping, period;
  int ns;             ///< sub-steps per sample
  std::size_t index;  ///< position in the damping-major output
};

std::vector<Oscillator> oscillators(const SpectrumOptions& o, double dt);
std::vector<double> linear_upsample(const std::vector<double>& a, int ns);
/// The excitation at dt/ns for the given short-period mode.
std::vector<double> excitation_for(const std::vector<double>& a, int ns, ShortPeriodMode mode);
/// Peaks of 16 oscillators over ag[0..n) (one NJ pass).
void nj_lanes(const double* ag, std::size_t n, const LaneCoeffs& c, LanePeaks& out);
void set_lane(LaneCoeffs& c, int lane, double omega, double zeta, double dt);

std::vector<SpectrumPoint> fft_spectrum(const TimeSeries& accel, const SpectrumOptions& o);

}  // namespace slosh::spectra::detail
