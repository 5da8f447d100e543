#include "slosh/spectra/spectrum_io.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "parse_util.hpp"
#include "slosh/common/gnuplot.hpp"
#include "slosh/common/io.hpp"
#include "slosh/common/units.hpp"

namespace slosh::spectra {

namespace {

std::vector<double> number_list(const std::string& text, const std::string& what) {
  std::vector<double> v;
  const std::string bad = detail::scan_numbers(text, v);
  if (!bad.empty()) throw InputError(fmt::format("{}: '{}' is not a number", what, bad));
  return v;
}

}  // namespace

std::vector<double> parse_period_lines(const std::vector<std::string>& lines, const std::string& name) {
  std::vector<double> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string l = lines[i].substr(0, lines[i].find('#'));
    if (detail::trim(l).empty()) continue;
    auto v = number_list(l, where(name, i + 1, "period"));
    out.insert(out.end(), v.begin(), v.end());
    if (out.size() > kMaxPeriods)
      throw InputError(where(name, i + 1, fmt::format("more than {} periods", kMaxPeriods)));
  }
  return out;
}

std::vector<double> parse_periods(const std::string& spec) {
  const std::string s = detail::trim(spec);
  if (s.empty()) throw InputError("--periods: empty");
  std::vector<double> out;
  if (s[0] == '@') {
    const std::filesystem::path file = s.substr(1);
    std::vector<std::string> lines;
    try {
      lines = read_lines(file, kMaxPeriods * 64);  // 64 bytes a period is generous
    } catch (const InputError& e) {
      throw InputError(fmt::format("--periods @FILE: {}", e.what()));
    }
    out = parse_period_lines(lines, file.string());
  } else if (s.find(':') != std::string::npos) {
    std::string t = s;
    for (auto& c : t)
      if (c == ':') c = ' ';
    const auto v = number_list(t, fmt::format("--periods {}", spec));
    if (v.size() != 3 || !(v[0] > 0) || !(v[1] > v[0]) || v[2] < 2 || v[2] != std::floor(v[2]))
      throw InputError(
          fmt::format("--periods {}: expected start:stop:count with 0 < start < stop, count >= 2", spec));
    if (v[2] > static_cast<double>(kMaxPeriods))
      throw InputError(fmt::format("--periods {}: count {} is more than the {} periods accepted", spec, v[2],
                                   kMaxPeriods));
    const auto n = static_cast<std::size_t>(v[2]);
    for (std::size_t i = 0; i < n; ++i)
      out.push_back(v[0] * std::pow(v[1] / v[0], static_cast<double>(i) / static_cast<double>(n - 1)));
  } else {
    out = number_list(s, fmt::format("--periods {}", spec));
  }
  if (out.empty()) throw InputError(fmt::format("--periods {}: no periods", spec));
  if (out.size() > kMaxPeriods)
    throw InputError(
        fmt::format("--periods {}: {} periods, more than the {} accepted", spec, out.size(), kMaxPeriods));
  for (double t : out)
    if (!(t > 0.0) || !std::isfinite(t))
      throw InputError(fmt::format("--periods {}: period {} must be positive", spec, t));
  return out;
}

std::vector<double> default_periods() { return parse_periods("0.01:20:100"); }

std::vector<double> parse_dampings(const std::string& list) {
  auto v = number_list(list, fmt::format("--damping {}", list));
  if (v.empty()) throw InputError("--damping: empty");
  if (v.size() > kMaxDampings)
    throw InputError(fmt::format("--damping: {} ratios, more than the {} accepted", v.size(), kMaxDampings));
  for (double z : v)
    if (!(z >= 0.0 && z < 1.0))
      throw InputError(fmt::format("--damping {}: {} is not a fraction of critical in [0, 1)", list, z));
  return v;
}

std::string spectrum_csv(const std::vector<SpectrumPoint>& pts, const std::vector<RotDPoint>& rotd,
                         const SpectrumCsvMeta& meta) {
  if (!rotd.empty() && rotd.size() != pts.size())
    throw InputError("spectrum_csv: RotD and spectrum differ in size");
  std::ostringstream o;
  std::vector<double> zs;
  for (const auto& p : pts)
    if (std::find(zs.begin(), zs.end(), p.damping) == zs.end()) zs.push_back(p.damping);
  std::string damp;
  for (double z : zs) damp += (damp.empty() ? "" : ",") + fmt::format("{}", z);
  o << "# slosh response spectrum (SI units; psa_g uses g = " << kGravity << " m/s2)\n";
  o << "# record: " << meta.record << "\n# format: " << meta.format << "\n# units: " << meta.units << "\n";
  o << "# damping: " << damp << "\n# mode: " << meta.mode
    << "\n# scale: " << (meta.scale.empty() ? "none" : meta.scale) << "\n";
  if (meta.synthetic) o << "# synthetic: true\n";
  for (const auto& e : meta.extra) o << "# " << e << "\n";
  o << "damping,period_s,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,psa_g"
    << (rotd.empty() ? "" : ",rotd50_psa_g,rotd100_psa_g") << "\n";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    o << fmt::format("{},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g},{:.8g}", p.damping, p.period, p.sd, p.sv,
                     p.sa, p.psv, p.psa, p.psa / kGravity);
    if (!rotd.empty())
      o << fmt::format(",{:.8g},{:.8g}", rotd[i].rotd50_psa / kGravity, rotd[i].rotd100_psa / kGravity);
    o << "\n";
  }
  return o.str();
}

void write_spectrum_csv(const std::filesystem::path& path, const std::vector<SpectrumPoint>& pts,
                        const std::vector<RotDPoint>& rotd, const SpectrumCsvMeta& meta) {
  write_text_atomic(path, spectrum_csv(pts, rotd, meta));
}

void plot_spectrum_png(const std::filesystem::path& png, const std::vector<SpectrumPoint>& pts,
                       const std::string& title) {
  std::map<double, std::pair<plot::Series, plot::Series>> by_damping;
  for (const auto& p : pts) {
    auto& [sa, sd] = by_damping[p.damping];
    sa.label = sd.label = fmt::format("damping {} %", p.damping * 100.0);
    sa.x.push_back(p.period);
    sa.y.push_back(p.sa / kGravity);
    sd.x.push_back(p.period);
    sd.y.push_back(p.sd);
  }
  plot::Figure fig;
  fig.title = title;
  plot::Panel a{"Absolute spectral acceleration SA", "Period T (s)", "SA (g)", true, true, {}};
  plot::Panel d{"Spectral displacement SD", "Period T (s)", "SD (m)", true, true, {}};
  for (auto& [z, s] : by_damping) {
    a.series.push_back(s.first);
    d.series.push_back(s.second);
  }
  fig.panels = {a, d};
  plot::write_png(fig, png);
}

}  // namespace slosh::spectra
