// Response spectra by the Nigam-Jennings recurrence (spectra.md §1.2) with oscillators of several
// periods advancing together in SIMD lanes: the recurrence is serial in time but independent across
// periods, so 16 oscillators share each broadcast excitation sample.
#include <algorithm>
#include <cmath>
#include <map>

#include "slosh/common/error.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/sdof.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "spectrum_internal.hpp"

namespace slosh::spectra {

void SpectrumOptions::validate() const {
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
  return x <= 0.0 ? 1 : static_cast<int>(x) + 1;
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
  // Buckets of equal ns share one interpolated excitation (computed once per ns, not per period).
  std::map<int, std::vector<std::size_t>> buckets;
  for (const auto& x : osc) buckets[x.ns].push_back(x.index);
  std::vector<std::vector<double>> signals;
  struct Block {
    std::size_t signal, first, count;
    int ns;
  };
  std::vector<Block> blocks;
  std::vector<std::size_t> order;
  for (const auto& [ns, ids] : buckets) {
    signals.push_back(excitation_for(accel.values, ns, o.short_period));
    for (std::size_t s = 0; s < ids.size(); s += kLanes)
      blocks.push_back(
          {signals.size() - 1, order.size() + s, std::min<std::size_t>(kLanes, ids.size() - s), ns});
    order.insert(order.end(), ids.begin(), ids.end());
  }
  std::vector<SpectrumPoint> out(osc.size());
  parallel_for(blocks.size(), 1, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t b = lo; b < hi; ++b) {
      const Block& blk = blocks[b];
      LaneCoeffs c{};
      const double h = accel.dt / blk.ns;
      for (int l = 0; l < kLanes; ++l) {  // unused lanes repeat the block's last oscillator
        const auto& x =
            osc[order[blk.first + std::min<std::size_t>(static_cast<std::size_t>(l), blk.count - 1)]];
        set_lane(c, l, 2.0 * kPi / x.period, x.damping, h);
      }
      LanePeaks p{};
      nj_lanes(signals[blk.signal].data(), signals[blk.signal].size(), c, p);
      for (std::size_t l = 0; l < blk.count; ++l) {
        const auto& x = osc[order[blk.first + l]];
        const double w = 2.0 * kPi / x.period;
        out[x.index] = {x.damping, x.period, p.sd[l], p.sv[l], p.sa[l], w * p.sd[l], w * w * p.sd[l]};
      }
    }
  });
  return out;
}

}  // namespace

std::vector<SpectrumPoint> response_spectrum(const TimeSeries& accel, const SpectrumOptions& options) {
  options.validate();
  if (accel.size() < 2 || !(accel.dt > 0.0))
    throw InputError("spectrum: record needs >= 2 samples and dt > 0");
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
