#pragma once
// Checkpoints (docs/solver.md section 4): the full state at a step boundary, written atomically (temp +
// rename). With the particle order, step counter (Shepard phase), time step and the output bookkeeping
// restored, a resumed run continues bitwise as the uninterrupted one.
#include <cstdint>
#include <filesystem>
#include <string>

#include "sph.hpp"

namespace slosh::solver::detail {

/// Where the output schedule stands, and how long the appended CSV files were at the checkpoint.
struct Bookkeeping {
  std::uint64_t next_out = 0, next_vtk = 0, next_series = 0, next_pressure = 0;
  std::uint64_t probes_bytes = 0, health_bytes = 0, series_bytes = 0;
};

template <int D>
void save_checkpoint(const std::filesystem::path& path, const Sim<D>& s, const Bookkeeping& bk,
                     const std::string& fingerprint);

/// Throws InputError if the file is missing, damaged or from a run with different physics.
template <int D>
void load_checkpoint(const std::filesystem::path& path, Sim<D>& s, Bookkeeping& bk,
                     const std::string& fingerprint);

/// The relaxed liquid (positions and ids, in the order relax() left them) under `key` (packing_key).
template <int D>
void save_packing(const std::filesystem::path& path, const Sim<D>& s, const std::string& key);
/// Reads it into `s` (then call Sim::rest_state()) and returns true when `path` holds `key`; false when the
/// file is missing or holds another key or dimension. Throws InputError if it is damaged or not a packing
/// state.
template <int D>
bool load_packing(const std::filesystem::path& path, Sim<D>& s, const std::string& key);

}  // namespace slosh::solver::detail
