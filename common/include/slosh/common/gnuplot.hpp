#pragma once
// Minimal PNG plotting through the `gnuplot` program (Debian gnuplot-nox), shared by spectra/ and
// pipeline/. A Figure holds one or more panels (stacked vertically, gnuplot multiplot); each panel holds
// line series. The data are written inline into a temporary gnuplot script (datablocks), gnuplot writes
// a temporary PNG beside the target, which is then renamed over it (atomic: a failed plot never leaves a
// half-written PNG). Errors throw IoError carrying gnuplot's own message.
//
// Example:
//   slosh::plot::Figure fig;
//   fig.title = "kobe_1995_KJMA_000.AT2";
//   auto& p = fig.panels.emplace_back();
//   p.xlabel = "Period T (s)"; p.ylabel = "SA (g)"; p.logx = p.logy = true;
//   p.series.push_back({"5 %", periods, sa});
//   slosh::plot::write_png(fig, "k.png");
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"

namespace slosh::plot {

/// One curve: y against x (same length). `style` is a gnuplot style: "lines", "points", "linespoints".
struct Series {
  std::string label;
  std::vector<double> x, y;
  std::string style = "lines";
};

/// One set of axes.
struct Panel {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
};

/// A PNG with panels stacked top to bottom.
struct Figure {
  std::string title;  ///< printed above all panels
  std::vector<Panel> panels;
  int width = 1000;  ///< pixels
  int height_per_panel = 450;
};

namespace detail {

/// A gnuplot single-quoted string literal (only '' needs escaping inside it).
inline std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c != '\n' && c != '\r')
      out += c;
  }
  return out + "'";
}

/// A POSIX shell single-quoted word.
inline std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

inline void write_panel(std::ostream& o, const Panel& p, std::size_t ip) {
  for (std::size_t is = 0; is < p.series.size(); ++is) {
    const Series& s = p.series[is];
    if (s.x.size() != s.y.size())
      throw IoError(fmt::format("plot series '{}': x and y differ in length", s.label));
    o << "$d" << ip << "_" << is << " << EOD\n";
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      // Log axes cannot show non-positive values: leave them out rather than let gnuplot fail.
      if ((p.logx && !(s.x[i] > 0)) || (p.logy && !(s.y[i] > 0))) continue;
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      o << fmt::format("{:.9g} {:.9g}\n", s.x[i], s.y[i]);
    }
    o << "EOD\n";
  }
  o << "set title " << quote(p.title) << "\n";
  o << "set xlabel " << quote(p.xlabel) << "\nset ylabel " << quote(p.ylabel) << "\n";
  o << (p.logx ? "set logscale x\n" : "unset logscale x\n");
  o << (p.logy ? "set logscale y\nset format y '%g'\n" : "unset logscale y\nset format y '% h'\n");
  o << "set format x '%g'\nset autoscale xfix\n";  // x range = the data's range
  if (p.series.empty()) {
    o << "plot 0 notitle\n";
    return;
  }
  o << "plot ";
  for (std::size_t is = 0; is < p.series.size(); ++is) {
    if (is) o << ", ";
    o << "$d" << ip << "_" << is << " using 1:2 with " << p.series[is].style << " lw 2 title "
      << quote(p.series[is].label);
  }
  o << "\n";
}

}  // namespace detail

/// The gnuplot script that write_png runs (exposed for tests and debugging).
inline std::string script(const Figure& fig, const std::filesystem::path& png) {
  std::ostringstream o;
  const std::size_t np = fig.panels.empty() ? 1 : fig.panels.size();
  const int h = fig.height_per_panel * static_cast<int>(np);
  // pngcairo when this gnuplot has it, else the libgd png terminal.
  o << fmt::format(
      "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {{ set terminal pngcairo noenhanced size {},{} "
      "font 'sans,11' }} else {{ set terminal png noenhanced size {},{} }}\n",
      fig.width, h, fig.width, h);
  o << "set output " << detail::quote(png.string()) << "\n";
  // The key sits outside the axes, so that no curve is hidden behind it.
  o << "set grid xtics ytics mxtics mytics\nset key outside right top vertical\nset termoption noenhanced\n";
  o << fmt::format("set multiplot layout {},1 title {}\n", np, detail::quote(fig.title));
  for (std::size_t ip = 0; ip < fig.panels.size(); ++ip) detail::write_panel(o, fig.panels[ip], ip);
  o << "unset multiplot\nset output\n";
  return o.str();
}

/// Renders `fig` into `png` (atomically). Throws IoError if gnuplot is missing or fails.
inline void write_png(const Figure& fig, const std::filesystem::path& png) {
  namespace fs = std::filesystem;
  if (!detail::gnuplot_available())
    throw IoError(fmt::format("{}: cannot plot: the 'gnuplot' program is not installed (Debian: gnuplot-nox)",
                              png.string()));
  if (png.has_parent_path()) fs::create_directories(png.parent_path());
  const std::string tag = ".tmp." + std::to_string(static_cast<long>(::getpid()));
  const fs::path tmp_png = png.string() + tag + ".png";
  const fs::path gp = png.string() + tag + ".gp";
  const fs::path err = png.string() + tag + ".err";
  write_text_atomic(gp, script(fig, tmp_png));
  const std::string cmd =
      fmt::format("gnuplot {} 2> {}", detail::shell_quote(gp.string()), detail::shell_quote(err.string()));
  const int rc = std::system(cmd.c_str());
  std::string msg;
  {
    std::ifstream e(err);
    std::ostringstream ss;
    ss << e.rdbuf();
    msg = ss.str();
  }
  std::error_code ec;
  fs::remove(gp, ec);
  fs::remove(err, ec);
  if (rc != 0 || !fs::exists(tmp_png) || fs::file_size(tmp_png, ec) == 0) {
    fs::remove(tmp_png, ec);
    throw IoError(fmt::format("{}: gnuplot failed (exit {}): {}", png.string(), rc, msg));
  }
  fs::rename(tmp_png, png, ec);
  if (ec) {
    fs::remove(tmp_png, ec);
    throw IoError(fmt::format("{}: cannot rename into place: {}", png.string(), ec.message()));
  }
}

}  // namespace slosh::plot
