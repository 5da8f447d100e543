#pragma once
// Output files of a run: probes.csv, health.csv, pressure profiles, VTK XML PolyData snapshots, run.json.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry.hpp"
#include "probes.hpp"

namespace slosh::solver::detail {

/// Columns of probes.csv (probes_header).
inline constexpr std::size_t kProbeColumns = 18;
std::string probes_header(const SimulationConfig& c, const TankModel& m);
std::string probe_line(const ProbeRow& r);
std::string health_header(const SimulationConfig& c);
std::string health_line(double t, const HealthRow& h);
std::string series_header(const SimulationConfig& c, const TankModel& m);
std::string series_line(double t, const Profile& p);
void write_profile(const std::filesystem::path& path, double t, const SimulationConfig& c, const TankModel& m,
                   const Profile& p);

/// One particle snapshot (liquid then boundary), as float arrays for VTK.
struct Snapshot {
  std::vector<float> xyz, vel, pressure, density;
  std::vector<std::uint8_t> type;  ///< 0 liquid, 1 bottom, 2 wall, 3 roof
  std::vector<std::uint32_t> id;
};
template <int D>
Snapshot snapshot(const Sim<D>& s);
/// VTK XML PolyData, appended raw binary (UInt32 headers), written atomically.
void write_vtp(const std::filesystem::path& path, const Snapshot& s);
/// The ParaView collection listing the snapshots written so far.
void write_pvd(const std::filesystem::path& path, const std::vector<std::pair<double, std::string>>& files);

/// A stable description of the physics of a run (SimulationConfig::result_json() without the fields a resume
/// may change, Affects::ResumableResult in config_fields.hpp); a checkpoint only resumes a run with the same
/// one.
std::string physics_fingerprint(const SimulationConfig& c);

}  // namespace slosh::solver::detail
