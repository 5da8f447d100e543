// Reading the solver's probes.csv and health.csv back (solver.md §3; columns named by their header row).
#include <cstdlib>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/pipeline/verify.hpp"

namespace slosh::pipeline::verify {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) f.push_back(item);
  return f;
}

/// Columns by name; '#' lines are passed to `comment`.
template <class Comment>
std::map<std::string, std::vector<double>> read_columns(const std::filesystem::path& p, Comment&& comment) {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> cols;
  std::size_t lineno = 0;
  for (const auto& l : read_lines(p)) {
    ++lineno;
    if (l.empty()) continue;
    if (l[0] == '#') {
      comment(l);
      continue;
    }
    const auto f = split(l);
    if (names.empty()) {
      names = f;
      continue;
    }
    if (f.size() != names.size())
      throw IoError(
          where(p.string(), lineno, fmt::format("{} fields, header has {}", f.size(), names.size())));
    for (std::size_t i = 0; i < f.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(f[i].c_str(), &end);
      if (end == f[i].c_str()) throw IoError(where(p.string(), lineno, "not a number: '" + f[i] + "'"));
      cols[names[i]].push_back(v);
    }
  }
  for (const auto& n : names) cols[n];  // present even with no data rows
  return cols;
}

std::vector<double> take(std::map<std::string, std::vector<double>>& c, const std::string& name,
                         const std::filesystem::path& p) {
  const auto it = c.find(name);
  if (it == c.end()) throw IoError(fmt::format("{}: no column '{}'", p.string(), name));
  return std::move(it->second);
}

}  // namespace

Probes read_probes(const std::filesystem::path& csv) {
  Probes p;
  auto c = read_columns(csv, [&](const std::string& l) {
    // "# probe lines: x = +1.37 m and x = -1.37 m, ..."
    const auto k = l.find("probe lines: x = +");
    if (k != std::string::npos) p.probe_x = std::strtod(l.c_str() + k + 18, nullptr);
  });
  p.t = take(c, "t_s", csv);
  p.ag = take(c, "ag_m_s2", csv);
  p.eta_pos = take(c, "eta_pos_m", csv);
  p.eta_neg = take(c, "eta_neg_m", csv);
  p.ke = take(c, "ke_J_per_kg", csv);
  p.roof = take(c, "roof_force_N", csv);
  p.shear = take(c, "base_shear_N", csv);
  p.moment = take(c, "base_moment_Nm", csv);
  p.mass = take(c, "mass_kg", csv);
  p.dt = take(c, "dt_s", csv);
  p.eta_pos_outer = take(c, "eta_pos_outer_m", csv);
  p.eta_neg_outer = take(c, "eta_neg_outer_m", csv);
  p.eta_wall_pos = take(c, "eta_wall_pos_m", csv);
  p.eta_wall_neg = take(c, "eta_wall_neg_m", csv);
  p.roof_peak = take(c, "roof_force_peak_N", csv);
  p.roof_impulse = take(c, "roof_impulse_Ns", csv);
  p.shear_peak = take(c, "base_shear_peak_N", csv);
  p.shear_impulse = take(c, "base_shear_impulse_Ns", csv);
  return p;
}

Health read_health(const std::filesystem::path& csv) {
  Health h;
  auto c = read_columns(csv, [](const std::string&) {});
  h.t = take(c, "t_s", csv);
  h.outside = take(c, "outside", csv);
  h.max_speed = take(c, "max_speed_m_s", csv);
  h.rho_min = take(c, "rho_min_kg_m3", csv);
  h.rho_max = take(c, "rho_max_kg_m3", csv);
  h.max_disp = take(c, "max_disp_m", csv);
  h.bottom_force = take(c, "bottom_force_N", csv);
  return h;
}

}  // namespace slosh::pipeline::verify
