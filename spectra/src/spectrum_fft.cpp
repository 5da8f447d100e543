// Frequency-domain SDOF response (docs/spectra.md §1.5, after pyrotd/Kottke), the independent cross-check of
// NJ. With the e^{+i w_f t} synthesis convention (FFTW backward), d/dt -> i w_f and
// H_sd(f) = 1 / (w_f^2 - w^2 - 2 i zeta w w_f) solves u'' + 2 zeta w u' + w^2 u = -a_g.
// Circular wrap-around is avoided by a trailing zero pad of ln(100)/(zeta w) s (free vibration decays
// to 1 %), rounded up to a fast FFT length; the response is band-limited upsampled to >= 10 samples per
// oscillator period by zero-extending its spectrum. Peaks are taken over the record's own duration.
#include <cmath>
#include <complex>

#include "slosh/common/units.hpp"
#include "spectrum_internal.hpp"

namespace slosh::spectra::detail {

namespace {

struct Peaks {
  double sd = 0, sv = 0, sa = 0;
};

Peaks fft_oscillator(const std::vector<double>& a, double dt, double omega, double zeta) {
  const std::size_t n = a.size();
  const double pad_s = std::log(100.0) / (zeta * omega);
  const std::size_t npad = fast_length(n + static_cast<std::size_t>(std::ceil(pad_s / dt)));
  const double period = 2.0 * kPi / omega;
  const int r = std::max(1, static_cast<int>(std::ceil(10.0 * dt / period)));
  const std::size_t m = npad * static_cast<std::size_t>(r);
  auto A = rfft(a, npad);
  if (npad % 2 == 0) A.back() *= 0.5;  // Nyquist bin shared between +-fs/2 once upsampled
  std::vector<std::complex<double>> U(m / 2 + 1), V(m / 2 + 1), S(m / 2 + 1);
  const double df = 1.0 / (static_cast<double>(npad) * dt);
  const std::complex<double> I(0.0, 1.0);
  for (std::size_t k = 0; k < A.size(); ++k) {
    const double wf = 2.0 * kPi * df * static_cast<double>(k);
    const std::complex<double> h =
        1.0 / std::complex<double>(wf * wf - omega * omega, -2.0 * zeta * omega * wf);
    U[k] = A[k] * h;
    V[k] = I * wf * U[k];
    S[k] = A[k] * (1.0 - wf * wf * h);  // u'' + a_g
  }
  const auto u = irfft(U, m), v = irfft(V, m), s = irfft(S, m);
  const std::size_t last = (n - 1) * static_cast<std::size_t>(r) + 1;
  const double scale = 1.0 / static_cast<double>(npad);
  Peaks p;
  for (std::size_t j = 0; j < last; ++j) {
    p.sd = std::max(p.sd, std::abs(u[j]));
    p.sv = std::max(p.sv, std::abs(v[j]));
    p.sa = std::max(p.sa, std::abs(s[j]));
  }
  p.sd *= scale, p.sv *= scale, p.sa *= scale;
  return p;
}

}  // namespace

std::vector<SpectrumPoint> fft_spectrum(const TimeSeries& accel, const SpectrumOptions& o) {
  // Serial: this is the cross-check path; each oscillator has its own padded length.
  std::vector<SpectrumPoint> out;
  for (double z : o.dampings)
    for (double t : o.periods) {
      const double w = 2.0 * kPi / t;
      const Peaks p = fft_oscillator(accel.values, accel.dt, w, z);
      out.push_back({z, t, p.sd, p.sv, p.sa, w * p.sd, w * w * p.sd});
    }
  return out;
}

}  // namespace slosh::spectra::detail
