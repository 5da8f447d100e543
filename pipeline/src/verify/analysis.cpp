// Signal analysis used by the SPH cases (internal.hpp).
#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "internal.hpp"
#include "slosh/common/units.hpp"

namespace slosh::pipeline::verify {

bool glob_match(const std::string& p, const std::string& s) {
  // Iterative matcher with backtracking to the last '*'.
  std::size_t i = 0, j = 0, star = std::string::npos, mark = 0;
  while (j < s.size()) {
    if (i < p.size() && (p[i] == '?' || p[i] == s[j])) {
      ++i, ++j;
    } else if (i < p.size() && p[i] == '*') {
      star = i++;
      mark = j;
    } else if (star != std::string::npos) {
      i = star + 1;
      j = ++mark;
    } else {
      return false;
    }
  }
  while (i < p.size() && p[i] == '*') ++i;
  return i == p.size();
}

nlohmann::json sim_config_json(const solver::SimulationConfig& c) { return c.result_json(); }

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

std::vector<double> interp(const std::vector<double>& t, const std::vector<double>& y,
                           const std::vector<double>& at) {
  std::vector<double> out;
  out.reserve(at.size());
  std::size_t k = 0;
  for (double x : at) {
    if (t.empty()) {
      out.push_back(kNaN);
      continue;
    }
    if (x <= t.front()) {
      out.push_back(y.front());
      continue;
    }
    if (x >= t.back()) {
      out.push_back(y.back());
      continue;
    }
    while (k + 1 < t.size() && t[k + 1] < x) ++k;
    while (k > 0 && t[k] > x) --k;
    const double f = (x - t[k]) / (t[k + 1] - t[k]);
    out.push_back(y[k] + f * (y[k + 1] - y[k]));
  }
  return out;
}

std::vector<double> slice(const std::vector<double>& t, const std::vector<double>& y, double t0, double t1) {
  std::vector<double> out;
  for (std::size_t i = 0; i < t.size() && i < y.size(); ++i)
    if (t[i] >= t0 - 1e-9 && t[i] <= t1 + 1e-9) out.push_back(y[i]);
  return out;
}

namespace {

double crossing_time(const std::vector<double>& t, const std::vector<double>& y, std::size_t from,
                     std::size_t to) {
  // The last sign change in (from, to]: linear interpolation between its two samples.
  for (std::size_t i = to; i > from; --i) {
    if ((y[i - 1] < 0) != (y[i] < 0)) {
      const double f = y[i - 1] / (y[i - 1] - y[i]);
      return t[i - 1] + f * (t[i] - t[i - 1]);
    }
  }
  return 0.5 * (t[from] + t[to]);
}

void add_peak(const std::vector<double>& t, const std::vector<double>& y, double c0, double c1, DecayFit& f) {
  std::size_t best = t.size();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > c0 && t[i] < c1 && (best == t.size() || std::abs(y[i]) > std::abs(y[best]))) best = i;
  if (best == t.size() || best == 0 || best + 1 >= t.size()) return;
  // Parabola through the three samples around the maximum of |y| (uniform spacing).
  const double ym = std::abs(y[best - 1]), y0 = std::abs(y[best]), yp = std::abs(y[best + 1]);
  const double den = ym - 2 * y0 + yp;
  const double s = den != 0 ? std::clamp(0.5 * (ym - yp) / den, -0.5, 0.5) : 0.0;
  f.peak_t.push_back(t[best] + s * (t[best + 1] - t[best]));
  f.peak_a.push_back(y0 - 0.25 * (ym - yp) * s);
}

/// Least-squares slope and intercept of y against x.
std::pair<double, double> line_fit(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
  const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  const double b = sxx > 0 ? sxy / sxx : kNaN;
  return {b, my - b * mx};
}

}  // namespace

DecayFit fit_free_decay(const std::vector<double>& t, const std::vector<double>& y, double hysteresis) {
  DecayFit f;
  const double eps = hysteresis * max_abs(y);
  if (t.size() < 5 || eps <= 0) return f;
  int state = 0;
  std::size_t last = 0;  // last sample where the state was confirmed
  for (std::size_t i = 0; i < y.size(); ++i) {
    const int s = y[i] > eps ? 1 : y[i] < -eps ? -1 : 0;
    if (s == 0) continue;
    if (state != 0 && s != state) f.crossings.push_back(crossing_time(t, y, last, i));
    last = i;
    state = s;
  }
  for (std::size_t k = 0; k + 1 < f.crossings.size(); ++k)
    add_peak(t, y, f.crossings[k], f.crossings[k + 1], f);
  if (f.crossings.size() >= 3) {
    std::vector<double> k(f.crossings.size());
    std::iota(k.begin(), k.end(), 0.0);
    f.period = 2.0 * line_fit(k, f.crossings).first;  // crossings every half period
  }
  if (f.peak_a.size() >= 2 && std::isfinite(f.period)) {
    std::vector<double> la;
    for (double a : f.peak_a) la.push_back(std::log(a));
    const double sigma = -line_fit(f.peak_t, la).first;
    const double wd = 2.0 * kPi / f.period;
    f.damping = sigma / std::sqrt(sigma * sigma + wd * wd);
  }
  return f;
}

PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] > 0 && y[i] > 0) lx.push_back(std::log(x[i])), ly.push_back(std::log(y[i]));
  PowerFit p;
  p.points = lx.size();
  if (lx.size() < 2) return p;
  const auto [b, a] = line_fit(lx, ly);
  p.order = b;
  p.coefficient = std::exp(a);
  return p;
}

std::vector<double> antisymmetric(const Probes& p) {
  std::vector<double> s(p.t.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.5 * (p.eta_pos[i] - p.eta_neg[i]);
  return s;
}

DecayFit fit_released_tilt(const Probes& p, double T1, double hysteresis) {
  std::vector<double> t, s;
  const auto a = antisymmetric(p);
  for (std::size_t i = 0; i < p.t.size(); ++i)
    if (p.t[i] >= 0.5 * T1) t.push_back(p.t[i]), s.push_back(a[i]);
  return fit_free_decay(t, s, hysteresis);
}

double j1p_zero(int n) {
  auto d = [](double x) { return std::cyl_bessel_j(0.0, x) - std::cyl_bessel_j(1.0, x) / x; };
  // The n-th zero of J1' lies in ((n - 0.5) pi - 0.4, (n + 0.25) pi) (they interlace with the zeros of J1).
  double lo = n == 1 ? 1.0 : (n - 0.5) * kPi - 0.4, hi = (n + 0.25) * kPi;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((d(lo) > 0) == (d(mid) > 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

std::string id_number(double v) {
  std::string s = fmt::format("{}", v);
  for (auto& c : s)
    if (c == '.') c = 'p';
  return s;
}

}  // namespace slosh::pipeline::verify
