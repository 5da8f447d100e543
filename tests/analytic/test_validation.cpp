// Validation on the real Kobe 1995 KJMA 000 record scaled to PGA 0.6 g (the paper's excitation level):
// peak wall elevation of the modal solution vs the response-spectrum estimate (docs/analytic.md §2.2, §2.3,
// §4.3).
#include <algorithm>
#include <cmath>

#include <doctest/doctest.h>

#include "shared_data.hpp"
#include "slosh/analytic/design.hpp"
#include "slosh/analytic/modal.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/spectra/record.hpp"

using namespace slosh;
using namespace slosh::analytic;

namespace {
TimeSeries kobe_06g() {
  const auto path = test::require_shared("records/kobe_1995_KJMA_000.AT2");
  auto rec = spectra::read_record(path);
  TimeSeries ag = rec.accel;
  const double s = 0.6 * kGravity / ag.peak_abs();
  for (double& v : ag.values) v *= s;
  return ag;
}
double peak(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}
}  // namespace

TEST_CASE("Kobe 0.6 g: peak wall elevation vs first-mode spectral estimate 0.405 L Sa/g and 0.837 R Sa/g") {
  const TimeSeries ag = kobe_06g();
  const ModalOptions opt;  // 8 modes, 0.5 % damping (the paper's spectra damping)
  const auto sp = SpectralSource::from_record(ag, opt.damping, "kobe");
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    const double H = 2.0;
    const auto r = modal_time_history(t, H, ag, opt);
    const double half = t.half_extent_x(), eta = peak(r.eta_pos);
    const double est = half * r.modes[0].wall_coefficient * sp.psa(r.modes[0].period) / kGravity;
    // Tolerance from the higher modes: |max|eta| - max|eta_1|| <= sum_{n>=2} max|eta_n|, and max|eta_n| =
    // half c_n PSA(T_n)/g exactly (PSA is max|w^2 D_n| of the same oscillator).
    double higher = 0.0;
    for (std::size_t k = 1; k < r.modes.size(); ++k)
      higher += half * r.modes[k].wall_coefficient * sp.psa(r.modes[k].period) / kGravity;
    MESSAGE(std::string(spec) << " fill 2.0 m: peak eta(+wall) = " << eta << " m, first-mode estimate " << est
                              << " m (T1 = " << r.modes[0].period
                              << " s, Sa = " << sp.psa(r.modes[0].period) / kGravity
                              << " g), higher-mode bound " << higher << " m, truncation "
                              << r.truncation_error << ", peak change 8->16 modes " << r.eta_peak_change_2n
                              << " m; peak Q = " << peak(r.base_shear) << " N, M_ebp = " << peak(r.moment_ebp)
                              << " N m, M_ibp = " << peak(r.moment_ibp) << " N m");
    CHECK(std::abs(eta - est) <= higher + 1e-9);
    // The first mode itself: max|eta_1| equals the estimate to round-off (same oscillator, same samples).
    double e1 = 0.0;
    for (double a : r.A[0]) e1 = std::max(e1, std::abs(half * r.modes[0].wall_coefficient * a / kGravity));
    CHECK(e1 == doctest::Approx(est).epsilon(1e-12));
    // Paper Table 3 (SPH, Kobe at 67 %): rect 0.51 m, circ 0.64 m. Printed for comparison, not asserted:
    // the paper's Kobe station/component is unknown (docs/study.md §6) and SPH is nonlinear.
    MESSAGE("paper Table 3 SPH amplitude (Kobe, 67 %): " << (t.is_box() ? 0.51 : 0.64) << " m");
  }
}

TEST_CASE("Kobe 0.6 g: modal time history is thread-count independent") {
  const TimeSeries ag = kobe_06g();
  ModalOptions opt;
  opt.modes = 16;
  const Tank t = Tank::parse("box:L=3,B=3,H=3");
  const auto a = with_threads(1, [&] { return modal_time_history(t, 2.85, ag, opt); });
  const auto b = with_threads(2, [&] { return modal_time_history(t, 2.85, ag, opt); });
  CHECK(a.eta_pos == b.eta_pos);
  CHECK(a.moment_ebp == b.moment_ebp);
}
