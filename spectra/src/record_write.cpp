// slosh's own motion file: '#' header + "time_s,accel_m_s2" rows; read back by the two-column reader.
#include <sstream>

#include "slosh/common/io.hpp"
#include "slosh/spectra/record.hpp"

namespace slosh::spectra {

std::string motion_csv(const TimeSeries& accel, const MotionFileMeta& meta) {
  std::ostringstream o;
  o << "# slosh motion file (two columns: time in s, ground acceleration in m/s2)\n";
  o << "# units: m/s2\n";
  o << fmt::format("# dt: {:.12g}\n# npts: {}\n", accel.dt, accel.size());
  o << "# source: " << meta.source << "\n";
  o << "# synthetic: " << (meta.synthetic ? "true" : "false") << "\n";
  for (const auto& [k, v] : meta.params) o << "# " << k << ": " << v << "\n";
  for (const auto& c : meta.comments) o << "# " << c << "\n";
  o << "time_s,accel_m_s2\n";
  for (std::size_t i = 0; i < accel.size(); ++i)
    o << fmt::format("{:.9g},{:.9g}\n", accel.dt * static_cast<double>(i), accel.values[i]);
  return o.str();
}

void write_motion_csv(const std::filesystem::path& path, const TimeSeries& accel,
                      const MotionFileMeta& meta) {
  if (accel.units != "m/s2")
    throw InputError(fmt::format("{}: motion must be in m/s2, not {}", path.string(), accel.units));
  write_text_atomic(path, motion_csv(accel, meta));
}

}  // namespace slosh::spectra
