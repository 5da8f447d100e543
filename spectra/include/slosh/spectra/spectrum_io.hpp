#pragma once
// Period lists, and the spectrum CSV / PNG writers used by `slosh spectrum` and by the pipeline.
#include <filesystem>
#include <string>
#include <vector>

#include "slosh/spectra/spectrum.hpp"

namespace slosh::spectra {

/// SPEC: a comma list "0.1,0.2,1", "start:stop:count" (log-spaced, inclusive), or "@file" (one period per
/// line or comma-separated; '#' comments). Throws InputError naming the SPEC (and file:line).
/// At most kMaxPeriods periods, each positive and finite; the record's own limits are checked by
/// SpectrumOptions::validate(accel).
std::vector<double> parse_periods(const std::string& spec);
/// The periods of the lines of an "@file" (numbers separated by blanks or commas, '#' starts a comment);
/// `name` stands for the file in messages ("name:3: ...").
std::vector<double> parse_period_lines(const std::vector<std::string>& lines, const std::string& name);
/// The default: 100 log-spaced periods from 0.01 s to 20 s.
std::vector<double> default_periods();
/// "0.005,0.05" -> {0.005, 0.05}; at most kMaxDampings, each in [0, 1).
std::vector<double> parse_dampings(const std::string& list);

/// '#' metadata of a spectrum CSV.
struct SpectrumCsvMeta {
  std::string record;  ///< path (and RotD partner)
  std::string format;  ///< record format name
  std::string units;   ///< units found in the file, and the output units
  std::string scale;   ///< "none" or "pga 0.6g (factor 1.23)"
  std::string mode;    ///< short-period mode and method
  bool synthetic = false;
  std::vector<std::string> extra;  ///< further '#' lines
};

/// The CSV text: '#' lines (record, format, units, damping, mode, scale), then the header
/// damping,period_s,sd_m,sv_m_s,sa_m_s2,psv_m_s,psa_m_s2,psa_g[,rotd50_psa_g,rotd100_psa_g].
/// `rotd` is empty or has one entry per point, in the same order.
std::string spectrum_csv(const std::vector<SpectrumPoint>& pts, const std::vector<RotDPoint>& rotd,
                         const SpectrumCsvMeta& meta);
void write_spectrum_csv(const std::filesystem::path& path, const std::vector<SpectrumPoint>& pts,
                        const std::vector<RotDPoint>& rotd, const SpectrumCsvMeta& meta);

/// PNG (gnuplot): SA (g) and SD (m) against period, log axes, one curve per damping.
void plot_spectrum_png(const std::filesystem::path& png, const std::vector<SpectrumPoint>& pts,
                       const std::string& title);

}  // namespace slosh::spectra
