#pragma once
// The files of one run directory and the output schedule (probes, health, pressure profiles and series,
// VTK snapshots, run.json). CSV files are appended during the run; their lengths at each checkpoint are
// recorded so that a resume truncates them back to the checkpoint.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "checkpoint.hpp"
#include "geometry.hpp"
#include "probes.hpp"
#include "slosh/solver/simulation.hpp"
#include "sph.hpp"

namespace slosh::solver::detail {

class RunFiles {
 public:
  RunFiles(const SimulationConfig& cfg, const TankModel& model);
  std::filesystem::path dir, probes, health, series, checkpoint, run_json, vtk_dir;

  void start();                        ///< fresh run: headers, truncating old files
  void reopen(const Bookkeeping& bk);  ///< resume: truncate the CSVs to the checkpoint, append
  /// Whether a probes.csv row falls due by time t (the end of the step about to be taken).
  bool probe_due_by(const Bookkeeping& bk, double t) const;
  /// Writes every output due at sim.t and advances the schedule. The time steps never land on output times,
  /// so the trajectory is the same for any output_dt: a probes.csv row at t_k inside the last step is
  /// interpolated between `before` (the measurement at the step's start, nullptr if none) and the step's
  /// end; profiles, series and snapshots are those of the step's end, at its time.
  template <int D>
  void write_due(Sim<D>& sim, Bookkeeping& bk, const std::function<double(double)>& ag,
                 const ProbeRow* before);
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
  template <int D>
  void write_probe_rows(Sim<D>& sim, Bookkeeping& bk, const std::function<double(double)>& ag,
                        const ProbeRow* before, const ProbeRow& after, const HealthRow& hr);
  std::filesystem::path vtk_path(std::uint64_t k) const;
};

}  // namespace slosh::solver::detail
