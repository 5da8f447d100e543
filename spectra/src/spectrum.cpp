// Response spectra by the Nigam-Jennings recurrence (docs/spectra.md §1.2) with oscillators of several
// periods advancing together in SIMD lanes: the recurrence is serial in time but independent across
// periods, so 16 oscillators share each broadcast excitation sample.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "slosh/common/error.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/sdof.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "spectrum_internal.hpp"

namespace slosh::spectra {

PeriodRange period_range(const TimeSeries& accel) {
  PeriodRange r;
  const std::size_t n = std::max<std::size_t>(accel.size(), 1);
  r.max_substeps = static_cast<int>(std::clamp<std::size_t>(kMaxSubsampled / n, 1, kMaxSubsteps));
  // ns = int(10 dt/T - 0.01) + 1 <= N holds for every T >= 10 dt / N.
  r.min = 10.0 * accel.dt / r.max_substeps;
  r.max = 2.0e4 * accel.dt;
  return r;
}

void SpectrumOptions::validate() const {
  if (periods.size() > kMaxPeriods)
    throw InputError(
        fmt::format("spectrum: {} periods, more than the {} accepted", periods.size(), kMaxPeriods));
  if (dampings.size() > kMaxDampings)
    throw InputError(
        fmt::format("spectrum: {} damping ratios, more than the {} accepted", dampings.size(), kMaxDampings));
  if (periods.empty()) throw InputError("spectrum: no periods given");
  for (double t : periods)
    if (!(t > 0.0) || !std::isfinite(t))
      throw InputError(fmt::format("spectrum: period {} s must be positive", t));
  if (dampings.empty()) throw InputError("spectrum: no damping ratios given");
  for (double z : dampings)
    if (!(z >= 0.0 && z < 1.0)) throw InputError(fmt::format("spectrum: damping {} must be in [0, 1)", z));
  if (method == SpectrumMethod::Fft)
    for (double z : dampings)
      if (!(z > 0.0))
        throw InputError("spectrum: the fft method needs damping > 0 (its zero pad is ln(100)/(zeta w))");
}

void SpectrumOptions::validate(const TimeSeries& accel, const std::string& what) const {
  validate();
  if (accel.size() < 2 || !(accel.dt > 0.0) || !std::isfinite(accel.dt))
    throw InputError(fmt::format("{}: the record needs >= 2 samples and a positive dt", what));
  const PeriodRange r = period_range(accel);
  for (double t : periods)
    if (!(t >= r.min && t <= r.max))
      throw InputError(
          fmt::format("{}: period {} s is outside the range this record supports, {:.6g} to {:.6g} s (dt = "
                      "{} s, {} samples: "
                      "below {:.6g} s the oscillator is rigid, SA = PGA, and would need more than {} "
                      "sub-steps per sample; "
                      "above 2e4 dt the Nigam-Jennings recurrence loses its digits)",
                      what, t, r.min, r.max, accel.dt, accel.size(), r.min, r.max_substeps));
  if (method != SpectrumMethod::Fft) return;
  for (double z : dampings)
    for (double t : periods) {
      // fft_oscillator's length: the record, a zero pad of ln(100)/(zeta w) s, upsampled by ceil(10 dt/T).
      const double pad = std::log(100.0) * t / (2.0 * kPi * z * accel.dt);
      const double up = std::max(1.0, std::ceil(10.0 * accel.dt / t));
      if ((static_cast<double>(accel.size()) + pad) * up > static_cast<double>(kMaxSubsampled))
        throw InputError(
            fmt::format("{}: the fft method at damping {} and period {} s needs {:.3g} samples (zero pad "
                        "ln(100)/(zeta w)), "
                        "more than {}; use --method nj or a larger damping",
                        what, z, t, (static_cast<double>(accel.size()) + pad) * up, kMaxSubsampled));
    }
}

std::string to_string(ShortPeriodMode m) {
  switch (m) {
    case ShortPeriodMode::None:
      return "none";
    case ShortPeriodMode::LinearSubstep:
      return "linear-substep";
    case ShortPeriodMode::FftResample:
      return "fft-resample";
  }
  return "?";
}
std::string to_string(SpectrumMethod m) { return m == SpectrumMethod::Fft ? "fft" : "nj"; }

ShortPeriodMode parse_short_period_mode(const std::string& name) {
  if (name == "none") return ShortPeriodMode::None;
  if (name == "linear-substep") return ShortPeriodMode::LinearSubstep;
  if (name == "fft-resample") return ShortPeriodMode::FftResample;
  throw InputError(
      fmt::format("short-period mode '{}': expected none, linear-substep or fft-resample", name));
}
SpectrumMethod parse_spectrum_method(const std::string& name) {
  if (name == "nj") return SpectrumMethod::NigamJennings;
  if (name == "fft") return SpectrumMethod::Fft;
  throw InputError(fmt::format("spectrum method '{}': expected nj or fft", name));
}

int substeps_for(double period, double dt) {
  // Boore TSPP icmpmx / Youngs & Idriss ucmpmx: ns = int(10 dt/T - 0.01) + 1.
  const double x = 10.0 * dt / period - 0.01;
  if (!(x > 0.0)) return 1;
  if (x >= static_cast<double>(std::numeric_limits<int>::max() - 1)) return std::numeric_limits<int>::max();
  return static_cast<int>(x) + 1;
}

namespace detail {

std::vector<double> linear_upsample(const std::vector<double>& a, int ns) {
  if (ns <= 1) return a;
  const std::size_t n = a.size();
  std::vector<double> out((n - 1) * static_cast<std::size_t>(ns) + 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double d = (a[i + 1] - a[i]) / ns;
    for (int k = 0; k < ns; ++k)
      out[i * static_cast<std::size_t>(ns) + static_cast<std::size_t>(k)] = a[i] + d * k;
  }
  out.back() = a.back();
  return out;
}

std::vector<double> excitation_for(const std::vector<double>& a, int ns, ShortPeriodMode mode) {
  if (ns <= 1) return a;
  if (mode == ShortPeriodMode::FftResample) return fft_upsample(a, ns);
  return linear_upsample(a, ns);
}

// Portable SIMD via GCC/Clang vector extensions; 4 vectors of 4 doubles = 16 lanes hide the latency of
// the serial recurrence. Multi-versioned for AVX-512 / AVX2+FMA / baseline with runtime dispatch.
typedef double v4d __attribute__((vector_size(32)));
constexpr int kVec = 4;

__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void nj_lanes(
    const double* ag, std::size_t n, const LaneCoeffs& c, LanePeaks& out) {
  v4d a11[kVec], a12[kVec], a21[kVec], a22[kVec], b11[kVec], b12[kVec], b21[kVec], b22[kVec], cu[kVec],
      cv[kVec];
  v4d u[kVec], v[kVec], mu[kVec], mv[kVec], ma[kVec];
  for (int k = 0; k < kVec; ++k) {
    for (int j = 0; j < 4; ++j) {
      const int l = 4 * k + j;
      a11[k][j] = c.a11[l], a12[k][j] = c.a12[l], a21[k][j] = c.a21[l], a22[k][j] = c.a22[l];
      b11[k][j] = c.b11[l], b12[k][j] = c.b12[l], b21[k][j] = c.b21[l], b22[k][j] = c.b22[l];
      cu[k][j] = c.w2[l], cv[k][j] = c.c2zw[l];
    }
    u[k] = v[k] = mu[k] = mv[k] = ma[k] = v4d{0, 0, 0, 0};
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double f0 = ag[i], f1 = ag[i + 1];
    for (int k = 0; k < kVec; ++k) {
      const v4d un = a11[k] * u[k] + a12[k] * v[k] + (b11[k] * f0 + b12[k] * f1);
      const v4d vn = a21[k] * u[k] + a22[k] * v[k] + (b21[k] * f0 + b22[k] * f1);
      u[k] = un;
      v[k] = vn;
      const v4d sa = cu[k] * un + cv[k] * vn;  // |u'' + a_g| = |2 zeta w v + w^2 u|
      const v4d au = un < 0 ? -un : un, av = vn < 0 ? -vn : vn, aa = sa < 0 ? -sa : sa;
      mu[k] = au > mu[k] ? au : mu[k];
      mv[k] = av > mv[k] ? av : mv[k];
      ma[k] = aa > ma[k] ? aa : ma[k];
    }
  }
  for (int k = 0; k < kVec; ++k)
    for (int j = 0; j < 4; ++j) {
      out.sd[4 * k + j] = mu[k][j];
      out.sv[4 * k + j] = mv[k][j];
      out.sa[4 * k + j] = ma[k][j];
    }
}

void set_lane(LaneCoeffs& c, int l, double omega, double zeta, double dt) {
  const auto nj = NigamJennings::make(omega, zeta, dt);
  c.a11[l] = nj.a11, c.a12[l] = nj.a12, c.a21[l] = nj.a21, c.a22[l] = nj.a22;
  c.b11[l] = nj.b11, c.b12[l] = nj.b12, c.b21[l] = nj.b21, c.b22[l] = nj.b22;
  c.w2[l] = omega * omega;
  c.c2zw[l] = 2.0 * zeta * omega;
}

std::vector<Oscillator> oscillators(const SpectrumOptions& o, double dt) {
  std::vector<Oscillator> osc;
  for (std::size_t id = 0; id < o.dampings.size(); ++id)
    for (std::size_t ip = 0; ip < o.periods.size(); ++ip) {
      const int ns = o.short_period == ShortPeriodMode::None ? 1 : substeps_for(o.periods[ip], dt);
      osc.push_back({o.dampings[id], o.periods[ip], ns, osc.size()});
    }
  return osc;
}

}  // namespace detail

namespace {

std::vector<SpectrumPoint> nj_spectrum(const TimeSeries& accel, const SpectrumOptions& o) {
  using namespace detail;
  const auto osc = oscillators(o, accel.dt);
  // Buckets of equal ns share one interpolated excitation, computed once per ns (not per period) and
  // freed before the next, so memory stays at one sub-stepped record however many buckets there are.
  std::map<int, std::vector<std::size_t>> buckets;
  for (const auto& x : osc) buckets[x.ns].push_back(x.index);
  std::vector<SpectrumPoint> out(osc.size());
  for (const auto& bucket : buckets) {
    const int ns = bucket.first;  // not a structured binding: clang 14 cannot capture one in a lambda
    const std::vector<std::size_t>& ids = bucket.second;
    const std::vector<double> signal = excitation_for(accel.values, ns, o.short_period);
    const std::size_t nblocks = (ids.size() + kLanes - 1) / kLanes;
    parallel_for(nblocks, 1, [&](std::size_t lo, std::size_t hi) {
      for (std::size_t b = lo; b < hi; ++b) {
        const std::size_t first = b * kLanes, count = std::min<std::size_t>(kLanes, ids.size() - first);
        LaneCoeffs c{};
        const double h = accel.dt / ns;
        for (int l = 0; l < kLanes; ++l) {  // unused lanes repeat the block's last oscillator
          const auto& x = osc[ids[first + std::min<std::size_t>(static_cast<std::size_t>(l), count - 1)]];
          set_lane(c, l, 2.0 * kPi / x.period, x.damping, h);
        }
        LanePeaks p{};
        nj_lanes(signal.data(), signal.size(), c, p);
        for (std::size_t l = 0; l < count; ++l) {
          const auto& x = osc[ids[first + l]];
          const double w = 2.0 * kPi / x.period;
          out[x.index] = {x.damping, x.period, p.sd[l], p.sv[l], p.sa[l], w * p.sd[l], w * w * p.sd[l]};
        }
      }
    });
  }
  return out;
}

}  // namespace

std::vector<SpectrumPoint> response_spectrum(const TimeSeries& accel, const SpectrumOptions& options) {
  options.validate(accel);
  if (options.method == SpectrumMethod::Fft) return detail::fft_spectrum(accel, options);
  return nj_spectrum(accel, options);
}

double percentile_linear(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double rank = q / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace slosh::spectra
