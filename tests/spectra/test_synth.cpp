// Synthetic motions: determinism, parameter checks, and the Fourier spectrum against its target A(f).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include "slosh/spectra/fas.hpp"
#include "slosh/spectra/synth.hpp"

namespace sp = slosh::spectra;

TEST_CASE("synthesize is deterministic for a seed and differs between seeds") {
  sp::SynthParams p;
  p.magnitude = 6.0;
  p.distance_km = 10;
  p.duration = 30;
  const auto a = sp::synthesize(p), b = sp::synthesize(p);
  CHECK(a.values == b.values);
  CHECK(a.size() == 3001);
  p.seed = 2;
  CHECK(sp::synthesize(p).values != a.values);
  const auto meta = sp::synth_meta(p);
  CHECK(meta.synthetic);
  CHECK(meta.params.size() >= 5);
}

TEST_CASE("synthetic parameters are validated") {
  sp::SynthParams p;
  p.distance_km = 100;
  CHECK_THROWS_AS(p.validate(), slosh::InputError);
  p = {};
  p.magnitude = 12;
  CHECK_THROWS_AS(p.validate(), slosh::InputError);
  p = {};
  p.duration = 1;
  CHECK_THROWS_AS(p.validate(), slosh::InputError);
}

TEST_CASE("synthetic FAS matches the target A(f) in 0.2-10 Hz (Konno-Ohmachi b = 40, 24 seeds)") {
  sp::SynthParams p;
  p.magnitude = 6.7;
  p.distance_km = 10;
  p.dt = 0.01;
  p.duration = 40;
  const int nseeds = 24;
  std::vector<double> fc;
  for (double f = 0.2; f <= 10.0001; f *= std::pow(10.0, 0.1)) fc.push_back(f);
  std::vector<double> power(fc.size(), 0.0);
  for (int s = 1; s <= nseeds; ++s) {
    p.seed = static_cast<std::uint64_t>(s);
    const auto fas = sp::fourier_amplitude(sp::synthesize(p));
    std::vector<double> a2(fas.amp.size());
    for (std::size_t k = 0; k < a2.size(); ++k) a2[k] = fas.amp[k] * fas.amp[k];
    const auto sm = sp::konno_ohmachi(fas.freq, a2, 40.0, fc);
    for (std::size_t j = 0; j < fc.size(); ++j) power[j] += sm[j] / nseeds;
  }
  double worst = 0;
  for (std::size_t j = 0; j < fc.size(); ++j) {
    const double ratio = std::sqrt(power[j]) / p.target_fas(fc[j]);
    worst = std::max(worst, std::abs(ratio - 1));
  }
  // By construction E|X|^2 = A^2 (the noise spectrum is normalised to unit mean square), so the ratio's
  // expectation is 1 and only its scatter needs a bound. At 0.2 Hz the b = 40 window (+-20 % of fc) spans
  // ~0.08 Hz, about one independent bin of the 13.6 s noise window, so 24 seeds give ~48 chi-square
  // degrees of freedom: relative std of the rms ~ 1/sqrt(2 * 48) = 10 %; 3 sigma = 30 % (measured: 15 %).
  std::printf("synthetic FAS / target, 0.2-10 Hz (%zu points): worst |ratio - 1| = %.3f\n", fc.size(), worst);
  CHECK(worst < 0.3);
}
