#pragma once
// Reading ground-motion records. Public API shared with analytic/, pipeline/ and app/ (keep stable).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "slosh/common/time_series.hpp"
#include "slosh/common/units.hpp"

namespace slosh::spectra {

enum class RecordFormat { PeerAt2, ElCentro4Line, Smc, Esm, TwoColumn, OneColumn };

/// "peer-at2", "elcentro-4line", "usgs-smc", "esm", "two-column", "one-column".
std::string to_string(RecordFormat f);

struct ReadOptions {
  std::optional<AccelUnit> units;  ///< overrides (or supplies, when the header has none) the units
  std::optional<double> dt;        ///< required for one-column files; checked against headers otherwise
};

struct Record {
  std::filesystem::path path;
  RecordFormat format = RecordFormat::TwoColumn;
  std::vector<std::string> header;  ///< header/comment lines as found (for metadata output)
  std::string description;          ///< one-line description (event, station, component) if known
  AccelUnit file_units = AccelUnit::G;
  bool units_from_header = false;  ///< false: from ReadOptions or a documented default
  bool synthetic = false;          ///< true when the file's header marks it synthetic
  TimeSeries accel;                ///< acceleration in m/s^2, t0 = 0
};

/// Reads any supported format, auto-detected from the content. Throws InputError naming file and line on
/// bad input (non-numeric token, declared NPTS/NDATA differing from the values found, non-uniform time
/// column, ...). Units: `options.units` if given, else the header's ("UNITS OF G", SMC = cm/s^2, ESM
/// UNITS key, "# units:" comment, a CSV column header "acc (g)"); a file that states none (for example a
/// bare two-column .dat file) is an InputError asking for --units: there is no silent default.
/// Only regular files of at most kMaxRecordBytes are read (a FIFO, a folder or a device is an InputError
/// before anything is opened).
Record read_record(const std::filesystem::path& path, const ReadOptions& options = {});

/// The largest record file read, bytes: 256 MiB is a 16-million-sample text record, 100 times the longest
/// published accelerograms; anything larger is refused before it is read into memory.
inline constexpr std::uintmax_t kMaxRecordBytes = 256u << 20;

/// read_record() on text already in memory; `name` stands for the file in messages. `format` forces one
/// reader instead of detecting it from the content (the fuzz targets use this to reach each reader).
Record parse_record(const std::string& text, const std::string& name, const ReadOptions& options = {},
                    std::optional<RecordFormat> format = std::nullopt);

/// Metadata of a motion file written by slosh (read back by read_record as "two-column").
struct MotionFileMeta {
  std::string source;  ///< record path or "synthetic"
  bool synthetic = false;
  std::vector<std::pair<std::string, std::string>>
      params;                         ///< e.g. {"magnitude","6.7"}, {"scale_pga_g","0.6"}
  std::vector<std::string> comments;  ///< extra free '#' lines (without the '#')
};

/// The text of a motion file: '#' header lines (format, units: m/s2, dt, npts, source, synthetic,
/// every parameter), a "time_s,accel_m_s2" column header, then one "t,a" row per sample (%.9g).
std::string motion_csv(const TimeSeries& accel, const MotionFileMeta& meta);
/// Writes motion_csv() atomically. `accel` must be in m/s^2.
void write_motion_csv(const std::filesystem::path& path, const TimeSeries& accel, const MotionFileMeta& meta);

}  // namespace slosh::spectra
