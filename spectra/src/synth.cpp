#include "slosh/spectra/synth.hpp"

#include <cmath>
#include <complex>
#include <random>

#include "fft_util.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/units.hpp"

namespace slosh::spectra {

namespace {
// Boore (2003) Table/eq. constants as fixed in docs/spectra.md.
constexpr double kRadiation = 0.55, kPartition = 0.70710678118654752, kFreeSurface = 2.0;
constexpr double kRho = 2.8, kBeta = 3.5, kR0 = 1.0;  // g/cm^3, km/s, km
constexpr double kEps = 0.2, kEta = 0.05;             // Saragoni-Hart window shape
constexpr double kLeadS = 4.0;                        // quiet lead before the noise window, s

/// Uniform in (0, 1] from the top 53 bits (defined bit-exactly, unlike std::uniform_real_distribution).
double uniform01(std::mt19937_64& g) { return (static_cast<double>(g() >> 11) + 1.0) * 0x1.0p-53; }
}  // namespace

void SynthParams::validate() const {
  auto bad = [](const char* k, double v, const char* why) {
    throw InputError(fmt::format("synthetic motion: {} = {} {}", k, v, why));
  };
  if (!(magnitude >= 3.0 && magnitude <= 9.0)) bad("magnitude", magnitude, "must be in [3, 9]");
  if (!(distance_km > 0.0 && distance_km <= 70.0))
    bad("distance", distance_km, "km must be in (0, 70] (G(R) = 1/R)");
  if (!(stress_drop_bar > 0.0 && stress_drop_bar <= 2000.0))
    bad("stress-drop", stress_drop_bar, "bar must be in (0, 2000]");
  if (!(kappa >= 0.0 && kappa <= 0.2)) bad("kappa", kappa, "s must be in [0, 0.2]");
  if (!(dt > 0.0 && dt <= 0.05)) bad("dt", dt, "s must be in (0, 0.05]");
  if (duration != 0.0 && !(duration >= window_length() + kLeadS))
    bad("duration", duration, "s must cover the 4 s lead plus the window 2 Td");
  if (duration > 2000.0) bad("duration", duration, "s is too long (max 2000)");
}

double SynthParams::seismic_moment() const { return std::pow(10.0, 1.5 * magnitude + 16.05); }
double SynthParams::corner_frequency() const {
  return 4.906e6 * kBeta * std::cbrt(stress_drop_bar / seismic_moment());
}
double SynthParams::source_duration() const { return 1.0 / corner_frequency() + 0.05 * distance_km; }
double SynthParams::window_length() const { return 2.0 * source_duration(); }
double SynthParams::default_duration() const { return std::max(kLeadS + 2.0 * window_length(), 20.0); }

double SynthParams::target_fas(double f) const {
  const double C =
      kRadiation * kPartition * kFreeSurface / (4.0 * kPi * kRho * kBeta * kBeta * kBeta * kR0) * 1e-20;
  const double f0 = corner_frequency();
  const double w = 2.0 * kPi * f;
  const double source = C * seismic_moment() * w * w / (1.0 + (f / f0) * (f / f0));
  const double q = 180.0 * std::pow(std::max(f, 1e-12), 0.45);
  const double path = (1.0 / distance_km) * std::exp(-kPi * f * distance_km / (q * kBeta));
  return 0.01 * source * path * std::exp(-kPi * kappa * f);  // cm/s -> m/s
}

TimeSeries synthesize(const SynthParams& p) {
  p.validate();
  const double dur = p.duration > 0.0 ? p.duration : p.default_duration();
  const auto n = static_cast<std::size_t>(std::llround(dur / p.dt)) + 1;
  const double teta = p.window_length();
  const double b = -kEps * std::log(kEta) / (1.0 + kEps * (std::log(kEps) - 1.0));
  const double c = b / kEps, a = std::pow(std::exp(1.0) / kEps, b);
  // The window starts after a quiet lead (kLeadS) and the FFT buffer is extended by zeros: multiplying by
  // A(f) is a zero-phase (two-sided) filter whose precursor (~1/(2 pi f0) s) must not wrap around onto
  // the start of the record. The output is the first n samples of the buffer.
  const std::size_t nfft = detail::fast_length(n + static_cast<std::size_t>(std::ceil(kLeadS / p.dt)));
  std::mt19937_64 gen(p.seed);
  std::vector<double> x(nfft, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = p.dt * static_cast<double>(i) - kLeadS;
    if (t < 0.0) continue;
    if (t > teta) break;
    const double z = std::sqrt(-2.0 * std::log(uniform01(gen))) * std::cos(2.0 * kPi * uniform01(gen));
    const double s = t / teta;
    x[i] = z * (s > 0.0 ? a * std::pow(s, b) * std::exp(-c * s) : 0.0);
  }
  auto X = detail::rfft(x, nfft);
  double ms = 0.0;
  for (const auto& v : X) ms += std::norm(v);
  const double norm = std::sqrt(ms / static_cast<double>(X.size()));
  const double df = 1.0 / (static_cast<double>(nfft) * p.dt);
  for (std::size_t k = 0; k < X.size(); ++k) X[k] *= p.target_fas(df * static_cast<double>(k)) / norm;
  auto y = detail::irfft(X, nfft);
  TimeSeries ts;
  ts.dt = p.dt;
  ts.units = "m/s2";
  ts.values.resize(n);
  const double scale = 1.0 / (static_cast<double>(nfft) * p.dt);  // x_j = (1/(N dt)) sum X_k e^{+i..}
  for (std::size_t i = 0; i < n; ++i) ts.values[i] = y[i] * scale;
  return ts;
}

MotionFileMeta synth_meta(const SynthParams& p) {
  MotionFileMeta m;
  m.source = "synthetic (stochastic point source, Boore 2003)";
  m.synthetic = true;
  m.params = {
      {"magnitude", fmt::format("{}", p.magnitude)},
      {"distance_km", fmt::format("{}", p.distance_km)},
      {"stress_drop_bar", fmt::format("{}", p.stress_drop_bar)},
      {"kappa_s", fmt::format("{}", p.kappa)},
      {"seed", fmt::format("{}", p.seed)},
      {"prng", "std::mt19937_64 + Box-Muller (top 53 bits)"},
      {"duration_s", fmt::format("{}", p.duration > 0 ? p.duration : p.default_duration())},
      {"corner_frequency_hz", fmt::format("{:.6g}", p.corner_frequency())},
      {"window_length_s", fmt::format("{:.6g}", p.window_length())},
      {"window_start_s", fmt::format("{}", kLeadS)},
      {"model",
       "A(f) = C M0 (2 pi f)^2/(1+(f/f0)^2) exp(-pi f R/(Q beta)) exp(-pi kappa f)/R, Q = 180 f^0.45"}};
  return m;
}

}  // namespace slosh::spectra
