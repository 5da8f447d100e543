#pragma once
// The files of one run directory and the output schedule (probes, health, pressure profiles and series,
// VTK snapshots, run.json). CSV files are appended during the run; their lengths at each checkpoint are
// recorded so that a resume truncates them back to the checkpoint.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "geometry.hpp"
#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

namespace slosh::solver::detail {

class RunFiles {
 public:
  RunFiles(const SimulationConfig& cfg, const TankModel& model);
  std::filesystem::path dir, probes, health, series, checkpoint, run_json, vtk_dir;

  void start();                        ///< fresh run: headers, truncating old files
  void reopen(const Bookkeeping& bk);  ///< resume: truncate the CSVs to the checkpoint, append
  double next_event(const Bookkeeping& bk) const;
  /// Writes every output due at sim.t and advances the schedule.
  template <int D>
  void write_due(Sim<D>& sim, Bookkeeping& bk, double ag);
  void flush(Bookkeeping& bk);
  void summarise(RunSummary& s) const;
  template <int D>
  void write_run_json(const Sim<D>& sim, const RunSummary& s, const std::string& status, double wall,
                      const std::string& message) const;

 private:
  const SimulationConfig& cfg_;
  const TankModel& model_;
  std::vector<double> ptimes_;
  std::ofstream probes_out_, health_out_, series_out_;
  bool due(double t_now, double t_event) const { return t_now >= t_event - 1e-9; }
  std::filesystem::path profile_path(double t) const;
  std::filesystem::path vtk_path(std::uint64_t k) const;
};

}  // namespace slosh::solver::detail
