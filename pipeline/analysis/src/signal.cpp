// Signal analysis shared by the study, the verification cases and the tests (analysis.hpp).
#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "slosh/common/units.hpp"
#include "slosh/pipeline/analysis.hpp"

namespace slosh::pipeline::analysis {

bool glob_match(const std::string& p, const std::string& s) {
  // Iterative matcher with backtracking to the last '*' (linear memory, no recursion on long ids).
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

bool id_matches(const std::string& pattern, const std::string& id) {
  if (pattern.find_first_of("*?") != std::string::npos) return glob_match(pattern, id);
  return id.find(pattern) != std::string::npos;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double max_window_sum(const std::vector<double>& v, std::size_t k) {
  double best = 0, run = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    run += v[i];
    if (i >= k) run -= v[i - k];
    best = std::max(best, run);
  }
  return best;
}

std::size_t whole_intervals(double window, double dt) {
  return static_cast<std::size_t>(std::max(1L, std::lround(window / dt)));
}

std::vector<double> interp(const std::vector<double>& t, const std::vector<double>& y,
                           const std::vector<double>& at) {
  if (t.empty()) return std::vector<double>(at.size(), kNaN);
  std::vector<double> out;
  out.reserve(at.size());
  std::size_t k = 0;
  for (double x : at) {
    if (x <= t.front()) {
      out.push_back(y.front());
      continue;
    }
    if (x >= t.back()) {
      out.push_back(y.back());
      continue;
    }
    while (k + 1 < t.size() && t[k + 1] < x) ++k;
    while (k > 0 && t[k] > x) --k;  // `at` need not be ascending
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

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  if (n < 2) return kNaN;
  // A constant series has zero variance: GSL then returns 0/0, i.e. NaN, as documented here.
  return gsl_stats_correlation(a.data(), 1, b.data(), 1, n);
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  LineFit f;
  if (n < 2) return f;
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  gsl_fit_linear(x.data(), 1, y.data(), 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  f.slope = c1;
  f.intercept = c0;
  return f;
}

PowerFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (x[i] > 0 && y[i] > 0) lx.push_back(std::log(x[i])), ly.push_back(std::log(y[i]));
  PowerFit p;
  p.points = lx.size();
  if (lx.size() < 2) return p;
  const LineFit l = fit_line(lx, ly);
  p.order = l.slope;
  p.coefficient = std::exp(l.intercept);
  return p;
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
    f.period = 2.0 * fit_line(k, f.crossings).slope;  // crossings every half period
  }
  if (f.peak_a.size() >= 2 && std::isfinite(f.period)) {
    std::vector<double> la;
    for (double a : f.peak_a) la.push_back(std::log(a));
    const double sigma = -fit_line(f.peak_t, la).slope;
    const double wd = 2.0 * kPi / f.period;
    f.damping = sigma / std::sqrt(sigma * sigma + wd * wd);
  }
  return f;
}

}  // namespace slosh::pipeline::analysis
