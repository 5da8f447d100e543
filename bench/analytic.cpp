// Benchmark of the analytic component: modal time history (Veletsos1984) on the Kobe 1995 KJMA 000 record
// scaled to 0.6 g, both study tanks at 67 % fill. Prints `key: value` lines (ms).
// Usage: build/bench/analytic [RECORD]   (default $SLOSH_SHARED_DIR or ../shared,
// /records/kobe_1995_KJMA_000.AT2)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "slosh/analytic/design.hpp"
#include "slosh/analytic/modal.hpp"
#include "slosh/common/parallel.hpp"
#include "slosh/spectra/processing.hpp"
#include "slosh/spectra/record.hpp"

namespace {
template <class F>
double time_ms(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
template <class F>
double median_ms(int reps, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) t.push_back(time_ms(f));
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  using namespace slosh;
  const char* env = std::getenv("SLOSH_SHARED_DIR");
  const std::string shared = env && *env ? env : "../shared";  // run from the repository root
  const std::string path = argc > 1 ? argv[1] : shared + "/records/kobe_1995_KJMA_000.AT2";
  auto rec = spectra::read_record(path);
  spectra::scale_to_pga(rec.accel, 0.6 * kGravity);
  std::printf("record: %s\nnpts: %zu\ndt_s: %g\n", path.c_str(), rec.accel.size(), rec.accel.dt);
  for (const char* spec : {"box:L=3,B=3,H=3", "cylinder:R=1.744,H=3"}) {
    const Tank t = Tank::parse(spec);
    analytic::ModalOptions opt;
    const std::string k = t.is_box() ? "box" : "cylinder";
    std::printf("%s_first_call_ms: %.3f\n", k.c_str(),
                time_ms([&] { analytic::modal_time_history(t, 2.0, rec.accel, opt); }));
    std::printf("%s_modal_8modes_ms: %.3f\n", k.c_str(),
                median_ms(21, [&] { analytic::modal_time_history(t, 2.0, rec.accel, opt); }));
    std::printf("%s_modal_8modes_1thread_ms: %.3f\n", k.c_str(), median_ms(21, [&] {
                  with_threads(1, [&] { return analytic::modal_time_history(t, 2.0, rec.accel, opt); });
                }));
    std::printf("%s_impulsive_series_ms: %.3f\n", k.c_str(),
                median_ms(21, [&] { analytic::impulsive_properties(t, 2.0); }));
    const auto sp = analytic::SpectralSource::from_record(rec.accel, 0.005, path);
    std::printf("%s_design_from_record_ms: %.3f\n", k.c_str(),
                median_ms(5, [&] { analytic::design_values(t, 2.0, sp, analytic::DesignOptions{}); }));
  }
  return 0;
}
