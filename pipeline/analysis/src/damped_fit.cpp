// Damping estimates that do not rest on one signal's zero crossings (analysis.hpp): a least-squares damped
// sinusoid (GSL's nonlinear least squares) and the decay of the sloshing energy's peaks.
#include <gsl/gsl_blas.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "slosh/common/units.hpp"
#include "slosh/pipeline/analysis.hpp"

namespace slosh::pipeline::analysis {

namespace {

struct Samples {
  const std::vector<double>* t;
  const std::vector<double>* y;
  double t0;
};

// x = (a, b, sigma, w, c): y(t) = exp(-sigma tau) (a cos w tau + b sin w tau) + c, tau = t - t0.
int residual(const gsl_vector* x, void* data, gsl_vector* f) {
  const auto& s = *static_cast<const Samples*>(data);
  const double a = gsl_vector_get(x, 0), b = gsl_vector_get(x, 1), sg = gsl_vector_get(x, 2),
               w = gsl_vector_get(x, 3), c = gsl_vector_get(x, 4);
  for (std::size_t i = 0; i < s.t->size(); ++i) {
    const double tau = (*s.t)[i] - s.t0;
    gsl_vector_set(f, i,
                   std::exp(-sg * tau) * (a * std::cos(w * tau) + b * std::sin(w * tau)) + c - (*s.y)[i]);
  }
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* data, gsl_matrix* J) {
  const auto& s = *static_cast<const Samples*>(data);
  const double a = gsl_vector_get(x, 0), b = gsl_vector_get(x, 1), sg = gsl_vector_get(x, 2),
               w = gsl_vector_get(x, 3);
  for (std::size_t i = 0; i < s.t->size(); ++i) {
    const double tau = (*s.t)[i] - s.t0, e = std::exp(-sg * tau), C = std::cos(w * tau),
                 S = std::sin(w * tau);
    gsl_matrix_set(J, i, 0, e * C);
    gsl_matrix_set(J, i, 1, e * S);
    gsl_matrix_set(J, i, 2, -tau * e * (a * C + b * S));
    gsl_matrix_set(J, i, 3, tau * e * (b * C - a * S));
    gsl_matrix_set(J, i, 4, 1.0);
  }
  return GSL_SUCCESS;
}

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
template <class T, void (*Free)(T*)>
using Owned = std::unique_ptr<T, Deleter<T, Free>>;
using Vector = Owned<gsl_vector, gsl_vector_free>;
using Matrix = Owned<gsl_matrix, gsl_matrix_free>;
using LinearWorkspace = Owned<gsl_multifit_linear_workspace, gsl_multifit_linear_free>;
using NonlinearWorkspace = Owned<gsl_multifit_nlinear_workspace, gsl_multifit_nlinear_free>;

// a, b, c by linear least squares at fixed sigma and w (the starting point of the nonlinear fit).
bool linear_start(const Samples& s, double sg, double w, gsl_vector* x) {
  const std::size_t n = s.t->size();
  Matrix X(gsl_matrix_alloc(n, 3)), cov(gsl_matrix_alloc(3, 3));
  Vector y(gsl_vector_alloc(n)), c(gsl_vector_alloc(3));
  for (std::size_t i = 0; i < n; ++i) {
    const double tau = (*s.t)[i] - s.t0, e = std::exp(-sg * tau);
    gsl_matrix_set(X.get(), i, 0, e * std::cos(w * tau));
    gsl_matrix_set(X.get(), i, 1, e * std::sin(w * tau));
    gsl_matrix_set(X.get(), i, 2, 1.0);
    gsl_vector_set(y.get(), i, (*s.y)[i]);
  }
  LinearWorkspace ws(gsl_multifit_linear_alloc(n, 3));
  double chisq = 0;
  if (gsl_multifit_linear(X.get(), y.get(), c.get(), cov.get(), &chisq, ws.get()) != GSL_SUCCESS)
    return false;
  gsl_vector_set(x, 0, gsl_vector_get(c.get(), 0));
  gsl_vector_set(x, 1, gsl_vector_get(c.get(), 1));
  gsl_vector_set(x, 2, sg);
  gsl_vector_set(x, 3, w);
  gsl_vector_set(x, 4, gsl_vector_get(c.get(), 2));
  return true;
}

// Period, damping and their standard errors from the fitted sigma, w and their covariance (scaled by the
// residual variance): T = 2 pi / w, zeta = sigma / sqrt(sigma^2 + w^2), first-order error propagation.
void derived(const gsl_vector* x, const gsl_matrix* cov, double s2, SinusoidFit& r) {
  const double a = gsl_vector_get(x, 0), b = gsl_vector_get(x, 1), sg = gsl_vector_get(x, 2),
               w = gsl_vector_get(x, 3);
  r.amplitude = std::hypot(a, b);
  r.offset = gsl_vector_get(x, 4);
  r.period = 2 * kPi / w;
  const double q = sg * sg + w * w, q32 = q * std::sqrt(q);
  r.damping = sg / std::sqrt(q);
  const double vs = s2 * gsl_matrix_get(cov, 2, 2), vw = s2 * gsl_matrix_get(cov, 3, 3),
               csw = s2 * gsl_matrix_get(cov, 2, 3);
  r.period_se = 2 * kPi / (w * w) * std::sqrt(vw);
  const double gs = w * w / q32, gw = -sg * w / q32;
  r.damping_se = std::sqrt(std::max(0.0, gs * gs * vs + gw * gw * vw + 2 * gs * gw * csw));
}

}  // namespace

SinusoidFit fit_damped_sinusoid(const std::vector<double>& t, const std::vector<double>& y, double period,
                                double damping) {
  SinusoidFit r;
  const std::size_t n = std::min(t.size(), y.size()), p = 5;
  if (n < 2 * p || !(period > 0) || !std::isfinite(damping)) return r;
  const std::vector<double> tt(t.begin(), t.begin() + static_cast<long>(n)),
      yy(y.begin(), y.begin() + static_cast<long>(n));
  const auto bad = [](double v) { return !std::isfinite(v); };
  if (std::any_of(tt.begin(), tt.end(), bad) || std::any_of(yy.begin(), yy.end(), bad)) return r;
  Samples s{&tt, &yy, tt.front()};
  const double w0 = 2 * kPi / period, z0 = std::clamp(damping, 0.0, 0.9);
  Vector x(gsl_vector_alloc(p));
  if (!linear_start(s, z0 * w0 / std::sqrt(1 - z0 * z0), w0, x.get())) return r;
  // No oscillation to fit (a flat signal): its Jacobian is singular and GSL's default error handler aborts.
  if (!(std::hypot(gsl_vector_get(x.get(), 0), gsl_vector_get(x.get(), 1)) > 1e-12 * max_abs(yy))) return r;
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residual, fdf.df = jacobian, fdf.fvv = nullptr, fdf.n = n, fdf.p = p, fdf.params = &s;
  gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
  NonlinearWorkspace ws(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, n, p));
  gsl_multifit_nlinear_init(x.get(), &fdf, ws.get());
  int info = 0;
  // xtol 1e-10: the parameters to 10 significant digits; gtol at GSL's recommended eps^(1/3).
  const int status = gsl_multifit_nlinear_driver(200, 1e-10, std::cbrt(GSL_DBL_EPSILON), 0.0, nullptr,
                                                 nullptr, &info, ws.get());
  r.iterations = gsl_multifit_nlinear_niter(ws.get());
  r.converged = status == GSL_SUCCESS;
  const gsl_vector* f = gsl_multifit_nlinear_residual(ws.get());
  double chisq = 0;
  gsl_blas_ddot(f, f, &chisq);
  Matrix cov(gsl_matrix_alloc(p, p));
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(ws.get()), 0.0, cov.get());
  derived(gsl_multifit_nlinear_position(ws.get()), cov.get(), chisq / static_cast<double>(n - p), r);
  r.rms_residual = std::sqrt(chisq / static_cast<double>(n)) / max_abs(yy);
  if (!(r.period > 0) || !std::isfinite(r.damping)) r.converged = false;
  return r;
}

EnergyDecay fit_energy_decay(const std::vector<double>& t, const std::vector<double>& e, double period) {
  // One maximum of the kinetic energy per half period (it peaks as the surface passes level). A window's
  // maximum on its first or last sample is a slope cut by the window, not a peak, and is left out.
  EnergyDecay r;
  const std::size_t n = std::min(t.size(), e.size());
  if (n < 3 || !(period > 0)) return r;
  const double half = 0.5 * period;
  std::vector<double> pt, lp;
  std::size_t i = 0;
  while (i < n) {
    const double end = t[i] + half;
    std::size_t j = i, best = i;
    for (; j < n && t[j] < end; ++j)
      if (e[j] > e[best]) best = j;
    if (j >= n) break;  // a partial last window
    if (best > i && best + 1 < j && e[best] > 0) pt.push_back(t[best]), lp.push_back(std::log(e[best]));
    i = j;
  }
  r.peaks = pt.size();
  if (pt.size() < 2) return r;
  // E ~ exp(-2 sigma t): sigma = -slope / 2, zeta = sigma / sqrt(sigma^2 + w_d^2).
  const double sg = -0.5 * fit_line(pt, lp).slope, w = 2 * kPi / period;
  r.damping = sg / std::sqrt(sg * sg + w * w);
  return r;
}

}  // namespace slosh::pipeline::analysis
