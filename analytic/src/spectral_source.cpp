// Pseudo-spectral accelerations for the design values: exact from a record, or interpolated (log-log
// in period) from a table written by `slosh spectrum`.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "slosh/analytic/design.hpp"
#include "slosh/common/error.hpp"
#include "slosh/common/io.hpp"
#include "slosh/spectra/sdof.hpp"

namespace slosh::analytic {

SpectralSource SpectralSource::from_record(TimeSeries ag, double damping, std::string origin) {
  if (ag.values.size() < 2 || !(ag.dt > 0.0))
    throw InputError(fmt::format("{}: record too short or bad dt", origin));
  if (!(damping >= 0.0 && damping < 1.0))
    throw InputError(fmt::format("damping {} must be in [0, 1)", damping));
  SpectralSource s;
  s.pga_ = ag.peak_abs();
  s.ag_ = std::move(ag);
  s.damping_ = damping;
  s.origin_ = std::move(origin);
  s.pga_source_ = "peak |a_g| of the record";
  return s;
}

SpectralSource SpectralSource::from_table(std::vector<double> periods, std::vector<double> psa,
                                          double damping, std::string origin) {
  if (periods.size() != psa.size() || periods.size() < 2)
    throw InputError(fmt::format("{}: a spectrum needs at least 2 periods at damping {}", origin, damping));
  std::vector<std::size_t> idx(periods.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return periods[a] < periods[b]; });
  SpectralSource s;
  for (std::size_t i : idx) {
    if (!(periods[i] > 0.0) || !(psa[i] > 0.0))
      throw InputError(
          fmt::format("{}: period {} s with PSA {}: both must be positive for log-log interpolation", origin,
                      periods[i], psa[i]));
    if (!s.periods_.empty() && periods[i] <= s.periods_.back())
      throw InputError(
          fmt::format("{}: period {} s appears twice at damping {}", origin, periods[i], damping));
    s.periods_.push_back(periods[i]);
    s.psa_.push_back(psa[i]);
  }
  s.damping_ = damping;
  s.origin_ = std::move(origin);
  s.pga_ = s.psa_.front();
  s.pga_source_ = fmt::format("PSA at the shortest tabulated period ({} s)", s.periods_.front());
  return s;
}

namespace {
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) {
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    while (!item.empty() && item.back() == ' ') item.pop_back();
    out.push_back(item);
  }
  return out;
}

double to_number(const std::string& s, const std::string& file, std::size_t line) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(where(file, line, fmt::format("'{}' is not a number", s)));
  return v;
}
}  // namespace

SpectralSource SpectralSource::from_csv(const std::filesystem::path& path, double damping) {
  const auto lines = read_lines(path);
  const std::string file = path.string();
  std::vector<std::string> header;
  std::size_t col_d = 0, col_t = 0, col_a = 0;
  std::vector<double> T, A, found;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& ln = lines[i];
    if (ln.empty() || ln[0] == '#') continue;
    const auto f = split_csv(ln);
    if (header.empty()) {
      header = f;
      auto col = [&](const char* name) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end())
          throw InputError(where(file, i + 1, fmt::format("header has no '{}' column", name)));
        return static_cast<std::size_t>(it - header.begin());
      };
      col_d = col("damping");
      col_t = col("period_s");
      col_a = col("psa_m_s2");
      continue;
    }
    if (f.size() != header.size())
      throw InputError(where(file, i + 1, fmt::format("{} fields, header has {}", f.size(), header.size())));
    const double d = to_number(f[col_d], file, i + 1);
    if (std::find(found.begin(), found.end(), d) == found.end()) found.push_back(d);
    if (std::abs(d - damping) > 1e-9) continue;
    T.push_back(to_number(f[col_t], file, i + 1));
    A.push_back(to_number(f[col_a], file, i + 1));
  }
  if (header.empty()) throw InputError(where(file, 0, "no header line (damping,period_s,...,psa_m_s2,...)"));
  if (T.empty()) {
    std::string list;
    for (double d : found) list += fmt::format("{}{}", list.empty() ? "" : ", ", d);
    throw InputError(
        where(file, 0, fmt::format("no rows at damping {} (dampings present: {})", damping, list)));
  }
  return from_table(std::move(T), std::move(A), damping, file);
}

double SpectralSource::psa(double period) const {
  if (!(period > 0.0)) throw InputError(fmt::format("spectral period {} s must be positive", period));
  if (periods_.empty()) {  // record: exact ordinate max |w^2 u| from the Nigam-Jennings recurrence
    std::vector<double> u;
    const double w = 2.0 * kPi / period;
    spectra::sdof_response(ag_.values, ag_.dt, w, damping_, &u, nullptr);
    double m = 0.0;
    for (double v : u) m = std::max(m, std::abs(v));
    return w * w * m;
  }
  const double tol = 1e-9 * period;
  if (period < periods_.front() - tol || period > periods_.back() + tol)
    throw InputError(fmt::format("{}: period {} s is outside the spectrum table ({} to {} s)", origin_,
                                 period, periods_.front(), periods_.back()));
  const double p = std::clamp(period, periods_.front(), periods_.back());
  auto hi = std::upper_bound(periods_.begin(), periods_.end(), p);
  if (hi == periods_.end()) return psa_.back();
  const auto j = static_cast<std::size_t>(hi - periods_.begin());
  const double f = std::log(p / periods_[j - 1]) / std::log(periods_[j] / periods_[j - 1]);
  return std::exp(std::log(psa_[j - 1]) + f * std::log(psa_[j] / psa_[j - 1]));
}

}  // namespace slosh::analytic
