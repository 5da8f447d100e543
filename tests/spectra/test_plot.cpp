// The gnuplot helper (common/include/slosh/common/gnuplot.hpp) used by `slosh spectrum --plot`.
#include <doctest/doctest.h>
#include <unistd.h>

#include <fstream>

#include "slosh/common/gnuplot.hpp"
#include "slosh/spectra/spectrum_io.hpp"
#include "temp_files.hpp"

TEST_CASE("write_png writes a PNG atomically and reports gnuplot's own error") {
  namespace fs = std::filesystem;
  const fs::path dir = slosh::test::fresh_path("plot");
  slosh::plot::Figure fig;
  fig.title = "it's a test";  // quote in a title must survive gnuplot and shell quoting
  slosh::plot::Panel p{"panel", "x (s)", "y (m)", true, true, {}};
  p.series.push_back({"a", {0.1, 1, 10}, {1, 2, 3}, "lines"});
  p.series.push_back({"b", {0.1, 1, 10}, {0, -1, 3}, "points"});  // non-positive y dropped on a log axis
  fig.panels = {p};
  const fs::path png = dir / "a.png";
  slosh::plot::write_png(fig, png);
  std::ifstream in(png, std::ios::binary);
  char sig[4] = {};
  in.read(sig, 4);
  CHECK(std::string(sig + 1, 3) == "PNG");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // no temporaries left

  fig.panels[0].series[0].style = "no-such-style";
  try {
    slosh::plot::write_png(fig, dir / "b.png");
    FAIL("no error");
  } catch (const slosh::IoError& e) {
    CHECK(std::string(e.what()).find("gnuplot failed") != std::string::npos);
  }
  CHECK(!fs::exists(dir / "b.png"));
  slosh::spectra::SpectrumPoint s{0.05, 1.0, 0.1, 0.2, 3.0, 0.6, 3.9};
  slosh::spectra::plot_spectrum_png(dir / "s.png", {s, {0.05, 2.0, 0.2, 0.2, 1.0, 0.6, 2.0}}, "spectrum");
  CHECK(fs::file_size(dir / "s.png") > 1000);
  fs::remove_all(dir);
}
