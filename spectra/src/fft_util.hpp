#pragma once
// Thin FFTW3 wrappers (real <-> half-complex), thread-safe planning, FFTW_ESTIMATE plans.
#include <complex>
#include <cstddef>
#include <vector>

namespace slosh::spectra::detail {

/// Smallest length >= n of the form 2^a 3^b 5^c (fast for FFTW).
std::size_t fast_length(std::size_t n);
/// Unnormalised forward DFT of x zero-padded to length n: n/2+1 bins, X_k = sum x_j exp(-2 pi i jk/n).
std::vector<std::complex<double>> rfft(const std::vector<double>& x, std::size_t n);
/// Unnormalised inverse of an n-point real signal's half spectrum (X.size() == n/2+1): sum X_k exp(+...).
std::vector<double> irfft(std::vector<std::complex<double>> X, std::size_t n);
/// Band-limited (Whittaker-Shannon, via zero-extended spectrum) upsampling by an integer factor;
/// returns (n-1)*factor+1 samples at dt/factor that pass through the original samples.
std::vector<double> fft_upsample(const std::vector<double>& x, int factor);

}  // namespace slosh::spectra::detail
