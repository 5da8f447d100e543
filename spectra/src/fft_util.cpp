#include "fft_util.hpp"

#include <fftw3.h>

#include <algorithm>

namespace slosh::spectra::detail {

std::size_t fast_length(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

// The FFTW planner is process-global; fftw_make_planner_thread_safe (FFTW >= 3.3.5, libfftw3_threads)
// installs a planner lock so pipeline tasks may plan concurrently. It must run before any planning
// starts, exactly once: a function-local static gives C++'s thread-safe one-time initialisation (an
// immutable flag afterwards, not mutable state).
static void plan_guard() {
  static const bool installed = (fftw_make_planner_thread_safe(), true);
  (void)installed;
}

std::vector<std::complex<double>> rfft(const std::vector<double>& x, std::size_t n) {
  plan_guard();
  std::vector<double> in(n, 0.0);
  std::copy_n(x.begin(), std::min(n, x.size()), in.begin());
  std::vector<std::complex<double>> out(n / 2 + 1);
  fftw_plan p = fftw_plan_dft_r2c_1d(static_cast<int>(n), in.data(),
                                     reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  fftw_execute(p);
  fftw_destroy_plan(p);
  return out;
}

std::vector<double> irfft(std::vector<std::complex<double>> X, std::size_t n) {
  plan_guard();
  X.resize(n / 2 + 1);
  std::vector<double> out(n);
  fftw_plan p = fftw_plan_dft_c2r_1d(static_cast<int>(n), reinterpret_cast<fftw_complex*>(X.data()),
                                     out.data(), FFTW_ESTIMATE);
  fftw_execute(p);
  fftw_destroy_plan(p);
  return out;
}

std::vector<double> fft_upsample(const std::vector<double>& x, int factor) {
  const std::size_t n = x.size();
  if (factor <= 1 || n < 2) return x;
  auto X = rfft(x, n);
  if (n % 2 == 0) X.back() *= 0.5;  // the Nyquist bin splits between +fs/2 and -fs/2 once upsampled
  const std::size_t m = n * static_cast<std::size_t>(factor);
  auto y = irfft(X, m);
  const double s = 1.0 / static_cast<double>(n);
  y.resize((n - 1) * static_cast<std::size_t>(factor) + 1);
  for (double& v : y) v *= s;
  return y;
}

}  // namespace slosh::spectra::detail
