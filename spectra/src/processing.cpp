#include "slosh/spectra/processing.hpp"

#include <cmath>
#include <complex>
#include <vector>

#include "slosh/common/error.hpp"

namespace slosh::spectra {

void convert_units(TimeSeries& ts, AccelUnit to) {
  const double f = to_si_factor(parse_accel_unit(ts.units)) / to_si_factor(to);
  for (double& v : ts.values) v *= f;
  ts.units = std::string(to_string(to));
}

Baseline parse_baseline(const std::string& name) {
  if (name == "none") return Baseline::None;
  if (name == "mean") return Baseline::Mean;
  if (name == "linear") return Baseline::Linear;
  throw InputError(fmt::format("baseline '{}': expected none, mean or linear", name));
}

void remove_baseline(TimeSeries& ts, Baseline b) {
  const std::size_t n = ts.size();
  if (b == Baseline::None || n == 0) return;
  double st = 0, sa = 0, stt = 0, sta = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i);
    st += t, sa += ts.values[i], stt += t * t, sta += t * ts.values[i];
  }
  const double dn = static_cast<double>(n);
  double slope = 0.0, icpt = sa / dn;
  if (b == Baseline::Linear && n > 1) {  // least squares a + b i
    slope = (dn * sta - st * sa) / (dn * stt - st * st);
    icpt = (sa - slope * st) / dn;
  }
  for (std::size_t i = 0; i < n; ++i) ts.values[i] -= icpt + slope * static_cast<double>(i);
}

void ButterworthOptions::validate(double dt) const {
  const double nyq = 0.5 / dt;
  if (order < 1 || order > 12) throw InputError(fmt::format("filter order {} must be 1..12", order));
  if (f_low < 0 || f_high < 0) throw InputError("filter corners must be >= 0 Hz");
  if (f_low == 0 && f_high == 0) throw InputError("filter: give a low and/or a high corner");
  if (f_low >= nyq || f_high >= nyq)
    throw InputError(fmt::format("filter corners must be below the Nyquist frequency {} Hz", nyq));
  if (f_low > 0 && f_high > 0 && f_low >= f_high)
    throw InputError(
        fmt::format("filter: low corner {} Hz must be below the high corner {} Hz", f_low, f_high));
}

namespace {

struct Biquad {
  double b0, b1, b2, a1, a2;  // y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2
};

/// Butterworth sections of one low- or high-pass of `order` at fc (bilinear, pre-warped K = tan(pi fc dt)).
std::vector<Biquad> sections(int order, double fc, double dt, bool highpass) {
  const double K = std::tan(kPi * fc * dt);
  std::vector<Biquad> s;
  for (int k = 1; k <= order / 2; ++k) {
    const double q = 1.0 / (2.0 * std::sin(kPi * (2 * k - 1) / (2.0 * order)));
    const double d = 1.0 + K / q + K * K;
    const double a1 = 2.0 * (K * K - 1.0) / d, a2 = (1.0 - K / q + K * K) / d;
    if (highpass)
      s.push_back({1.0 / d, -2.0 / d, 1.0 / d, a1, a2});
    else
      s.push_back({K * K / d, 2 * K * K / d, K * K / d, a1, a2});
  }
  if (order % 2 == 1) {
    const double a1 = (K - 1.0) / (K + 1.0);
    if (highpass)
      s.push_back({1.0 / (1.0 + K), -1.0 / (1.0 + K), 0.0, a1, 0.0});
    else
      s.push_back({K / (1.0 + K), K / (1.0 + K), 0.0, a1, 0.0});
  }
  return s;
}

void run(std::vector<double>& x, const std::vector<Biquad>& secs) {
  for (const auto& s : secs) {
    double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
    for (double& v : x) {
      const double y = s.b0 * v + s.b1 * x1 + s.b2 * x2 - s.a1 * y1 - s.a2 * y2;
      x2 = x1, x1 = v, y2 = y1, y1 = y;
      v = y;
    }
  }
}

}  // namespace

void butterworth(TimeSeries& ts, const ButterworthOptions& o) {
  o.validate(ts.dt);
  std::vector<Biquad> secs;
  if (o.f_low > 0) secs = sections(o.order, o.f_low, ts.dt, true);
  if (o.f_high > 0) {
    auto lp = sections(o.order, o.f_high, ts.dt, false);
    secs.insert(secs.end(), lp.begin(), lp.end());
  }
  run(ts.values, secs);
  if (o.zero_phase) {
    std::vector<double> r(ts.values.rbegin(), ts.values.rend());
    run(r, secs);
    ts.values.assign(r.rbegin(), r.rend());
  }
}

double butterworth_gain(const ButterworthOptions& o, double dt, double f) {
  const double tf = std::tan(kPi * f * dt);
  const double n2 = 2.0 * o.order;
  double g = 1.0;
  if (o.f_low > 0) g *= 1.0 / std::sqrt(1.0 + std::pow(std::tan(kPi * o.f_low * dt) / tf, n2));
  if (o.f_high > 0) g *= 1.0 / std::sqrt(1.0 + std::pow(tf / std::tan(kPi * o.f_high * dt), n2));
  return g;
}

double scale_to_pga(TimeSeries& ts, double target_pga) {
  const double pga = ts.peak_abs();
  if (!(pga > 0.0)) throw InputError("cannot scale a record whose PGA is zero");
  if (!(target_pga > 0.0)) throw InputError(fmt::format("target PGA {} must be positive", target_pga));
  const double f = target_pga / pga;
  for (double& v : ts.values) v *= f;
  return f;
}

TimeSeries resample_linear(const TimeSeries& ts, double new_dt) {
  if (!(new_dt > 0.0)) throw InputError(fmt::format("resample: dt {} must be positive", new_dt));
  TimeSeries out;
  out.dt = new_dt;
  out.t0 = ts.t0;
  out.units = ts.units;
  const auto n = static_cast<std::size_t>(std::floor(ts.duration() / new_dt * (1.0 + 1e-12))) + 1;
  out.values.resize(n);
  for (std::size_t i = 0; i < n; ++i) out.values[i] = ts.at(ts.t0 + new_dt * static_cast<double>(i));
  return out;
}

}  // namespace slosh::spectra
