#pragma once
// Linear SDOF oscillator under ground acceleration, integrated with the Nigam & Jennings (1969)
// piecewise-exact recurrence (docs/spectra.md §1.2):  u'' + 2 zeta w u' + w^2 u = -a_g(t),
// a_g linear between samples. Exact for any dt; used by the spectra and by the analytic modal model.
#include <cmath>
#include <vector>

namespace slosh::spectra {

/// The eight recurrence coefficients x_{i+1} = A x_i + B [a_g,i; a_g,i+1], forcing -a_g (docs/spectra.md
/// §1.2, EERL 1968 eq. 2.7d/e).
struct NigamJennings {
  double a11, a12, a21, a22;
  double b11, b12, b21, b22;

  static NigamJennings make(double omega, double zeta, double dt) {
    const double s = std::sqrt(1.0 - zeta * zeta);
    const double wd = omega * s;
    const double E = std::exp(-zeta * omega * dt);
    const double S = std::sin(wd * dt);
    const double C = std::cos(wd * dt);
    const double w2 = omega * omega;
    const double p = (2.0 * zeta * zeta - 1.0) / (w2 * dt);
    const double q = 2.0 * zeta / (w2 * omega * dt);
    NigamJennings c{};
    c.a11 = E * (zeta / s * S + C);
    c.a12 = E * S / wd;
    c.a21 = -(omega / s) * E * S;
    c.a22 = E * (C - zeta / s * S);
    c.b11 = E * ((p + zeta / omega) * S / wd + (q + 1.0 / w2) * C) - q;
    c.b12 = -E * (p * S / wd + q * C) - 1.0 / w2 + q;
    c.b21 = E * ((p + zeta / omega) * (C - zeta / s * S) - (q + 1.0 / w2) * (wd * S + zeta * omega * C)) +
            1.0 / (w2 * dt);
    c.b22 = -E * (p * (C - zeta / s * S) - q * (wd * S + zeta * omega * C)) - 1.0 / (w2 * dt);
    return c;
  }
};

/// Zero-order-hold (step-invariant) variant used by USGS PRISM (docs/spectra.md §1.3):
/// y_{k} = A y_{k-1} + [e, f]^T a_k for u'' + 2 zeta w u' + w^2 u = +a_g (PRISM's sign), A = the NJ A,
/// e = (1 - a11)/w^2, f = a12. Offered for comparison with PRISM; NJ (first-order hold) is the default.
struct ZeroOrderHold {
  double a11, a12, a21, a22;
  double e, f;

  static ZeroOrderHold make(double omega, double zeta, double dt) {
    const auto nj = NigamJennings::make(omega, zeta, dt);
    return ZeroOrderHold{nj.a11, nj.a12, nj.a21, nj.a22, (1.0 - nj.a11) / (omega * omega), nj.a12};
  }
};

/// Relative displacement u and velocity v at every sample of `ag` (from rest). Either output may be null.
inline void sdof_response(const std::vector<double>& ag, double dt, double omega, double zeta,
                          std::vector<double>* u_out, std::vector<double>* v_out) {
  const auto c = NigamJennings::make(omega, zeta, dt);
  const std::size_t n = ag.size();
  if (u_out) u_out->assign(n, 0.0);
  if (v_out) v_out->assign(n, 0.0);
  double u = 0.0, v = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    // With these B coefficients the recurrence already solves u'' + ... = -a_g (checked: a step
    // a_g = -1 gives u = (1 - cos wt)/w^2).
    const double f0 = ag[i], f1 = ag[i + 1];
    const double un = c.a11 * u + c.a12 * v + c.b11 * f0 + c.b12 * f1;
    const double vn = c.a21 * u + c.a22 * v + c.b21 * f0 + c.b22 * f1;
    u = un;
    v = vn;
    if (u_out) (*u_out)[i + 1] = u;
    if (v_out) (*v_out)[i + 1] = v;
  }
}

}  // namespace slosh::spectra
