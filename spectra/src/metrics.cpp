#include "slosh/spectra/metrics.hpp"

#include <cmath>

#include "slosh/common/error.hpp"
#include "slosh/common/units.hpp"
#include "slosh/spectra/fas.hpp"
#include "slosh/spectra/spectrum.hpp"
#include "slosh/spectra/spectrum_io.hpp"

namespace slosh::spectra {

namespace {

std::vector<double> integrate(const std::vector<double>& a, double dt) {
  std::vector<double> v(a.size(), 0.0);
  for (std::size_t i = 1; i < a.size(); ++i) v[i] = v[i - 1] + 0.5 * dt * (a[i - 1] + a[i]);
  return v;
}

void peak(const std::vector<double>& x, double dt, double& value, double& time) {
  value = 0, time = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (std::abs(x[i]) > value) value = std::abs(x[i]), time = dt * static_cast<double>(i);
}

/// Time at which the normalised Husid curve first reaches `frac` (linear between samples).
double husid_time(const std::vector<double>& h, double dt, double frac) {
  const double target = frac * h.back();
  for (std::size_t i = 1; i < h.size(); ++i)
    if (h[i] >= target) {
      const double d = h[i] - h[i - 1];
      const double s = d > 0 ? (target - h[i - 1]) / d : 0.0;
      return dt * (static_cast<double>(i - 1) + s);
    }
  return dt * static_cast<double>(h.size() - 1);
}

std::vector<double> squared(const std::vector<double>& a) {
  std::vector<double> a2(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) a2[i] = a[i] * a[i];
  return a2;
}

}  // namespace

double arias_time(const TimeSeries& a, double fraction) {
  if (a.size() < 2 || !(a.dt > 0)) throw InputError("arias time: need >= 2 samples and dt > 0");
  const auto husid = integrate(squared(a.values), a.dt);
  return a.t0 + (husid.back() > 0 ? husid_time(husid, a.dt, fraction) : 0.0);
}

RecordMetrics record_metrics(const TimeSeries& a) {
  if (a.size() < 2 || !(a.dt > 0)) throw InputError("record metrics: need >= 2 samples and dt > 0");
  RecordMetrics m;
  m.npts = a.size();
  m.dt = a.dt;
  m.duration = a.duration();
  peak(a.values, a.dt, m.pga, m.pga_time);
  const auto v = integrate(a.values, a.dt);
  const auto d = integrate(v, a.dt);
  peak(v, a.dt, m.pgv, m.pgv_time);
  peak(d, a.dt, m.pgd, m.pgd_time);
  std::vector<double> aa(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) aa[i] = std::abs(a.values[i]);
  const auto husid = integrate(squared(a.values), a.dt);
  m.arias = kPi / (2.0 * kGravity) * husid.back();
  m.cav = integrate(aa, a.dt).back();
  if (husid.back() > 0) {
    const double t5 = husid_time(husid, a.dt, 0.05);
    m.d5_75 = husid_time(husid, a.dt, 0.75) - t5;
    m.d5_95 = husid_time(husid, a.dt, 0.95) - t5;
  }
  // Housner intensity: PSV at 5 % on 50 log-spaced periods 0.1-2.5 s, trapezoidal in T.
  SpectrumOptions so;
  so.periods = parse_periods("0.1:2.5:50");
  so.dampings = {0.05};
  const auto hs = response_spectrum(a, so);
  for (std::size_t i = 1; i < hs.size(); ++i)
    m.housner += 0.5 * (hs[i].psv + hs[i - 1].psv) * (hs[i].period - hs[i - 1].period);
  so.periods = parse_periods("0.02:10:200");
  double best = -1;
  for (const auto& p : response_spectrum(a, so))
    if (p.psa > best) best = p.psa, m.predominant_period = p.period;
  const auto fas = fourier_amplitude(a);
  double num = 0, den = 0;
  for (std::size_t k = 0; k < fas.freq.size(); ++k)
    if (fas.freq[k] >= 0.25 && fas.freq[k] <= 20.0) {
      const double c2 = fas.amp[k] * fas.amp[k];
      num += c2 / fas.freq[k];
      den += c2;
    }
  m.mean_period = den > 0 ? num / den : 0.0;
  return m;
}

}  // namespace slosh::spectra
