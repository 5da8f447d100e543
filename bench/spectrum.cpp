// Benchmark of the NJ response spectrum (docs/spectra.md; results in BENCHMARKS.md): a 16 000-sample record,
// 200 periods, damping 0.005 and 0.05 = 6.4 million oscillator steps, SD + SV + SA. Prints `key: value`
// lines.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

#include "slosh/common/parallel.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/spectrum_io.hpp"

namespace sp = slosh::spectra;

namespace {
/// Best of `reps` wall-clock runs, ms.
template <class F>
double best_ms(int reps, F&& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    const auto t1 = std::chrono::steady_clock::now();
    best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return best;
}
}  // namespace

int main() {
  slosh::TimeSeries ts;
  ts.dt = 0.005;
  std::mt19937_64 g(1);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 16000; ++i) ts.values.push_back(n(g));
  sp::SpectrumOptions o;
  o.periods = sp::parse_periods("0.05:10:200");  // T >= 10 dt: one NJ step per sample (no sub-steps)
  o.dampings = {0.005, 0.05};
  o.short_period = sp::ShortPeriodMode::None;
  const double steps = 16000.0 * 200.0 * 2.0;
  double checksum = 0;
  auto run = [&] {
    const auto s = sp::response_spectrum(ts, o);
    checksum = s[17].sd + s[333].sa;
  };
  const int reps = 15;
  const double ms1 = slosh::with_threads(1, [&] { return best_ms(reps, run); });
  const double msn = best_ms(reps, run);
  // PEER-style: 0.01-20 s with Boore's linear sub-steps for T < 10 dt (more steps at short periods).
  o.periods = sp::parse_periods("0.01:20:200");
  o.short_period = sp::ShortPeriodMode::LinearSubstep;
  const double ms_sub = slosh::with_threads(1, [&] { return best_ms(5, run); });
  std::printf("record_samples: 16000\nperiods: 200\ndampings: 2\noscillator_steps: %.0f\n", steps);
  std::printf("threads: %d\n", slosh::max_threads());
  std::printf("ms_1_thread: %.3f\nms_all_threads: %.3f\n", ms1, msn);
  std::printf("oscillator_steps_per_s: %.4g\noscillator_steps_per_s_all_threads: %.4g\n",
              steps / (ms1 * 1e-3), steps / (msn * 1e-3));
  std::printf("ms_1_thread_linear_substep_0.01-20s: %.3f\n", ms_sub);
  std::printf("repetitions: %d (best of)\nchecksum: %.9g\n", reps, checksum);
  return 0;
}
