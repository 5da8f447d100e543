#pragma once
// Reading ground-motion records. Public API shared with analytic/, pipeline/ and app/ (keep stable).
#include <filesystem>
#include <optional>
#include <string>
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
  bool units_from_header = false;   ///< false: from ReadOptions or a documented default
  bool synthetic = false;           ///< true when the file's header marks it synthetic
  TimeSeries accel;                 ///< acceleration in m/s^2, t0 = 0
};

/// Reads any supported format, auto-detected. Throws InputError naming file and line on bad input.
Record read_record(const std::filesystem::path& path, const ReadOptions& options = {});

}  // namespace slosh::spectra
