#pragma once
// The bad-input catalogue of docs/reliability.md as data: each probe makes its bad input in a scratch
// folder, runs one slosh command on it and states the exit code and what stderr (and stdout) must say.
// test_catalogue.cpp runs every probe; the multi-step ones (signals, reruns, damaged outputs) are the
// scenarios of test_scenarios.cpp. A test checks that docs/reliability.md lists exactly these ids.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace slosh::test {

struct Probe {
  std::string id;       ///< "record-inf-value" (the docs/reliability.md row)
  std::string kind;     ///< record, spectrum, cli, simulate, output, study
  std::string command;  ///< slosh's arguments; {dir} is the scratch folder
  int exit_code = 2;
  std::vector<std::string> stderr_has;  ///< substrings ({dir} substituted)
  std::vector<std::string> stdout_has{};
  std::function<void(const std::filesystem::path& dir)> setup{};
  std::string stdout_to{};               ///< "" = a file in {dir}; e.g. "/dev/full"
  std::vector<std::string> unchanged{};  ///< files (relative to {dir}) that must keep their bytes
};

/// Every probe, in the order of docs/reliability.md.
const std::vector<Probe>& catalogue();

/// The ids of the scenario tests (test_scenarios.cpp), also rows of docs/reliability.md.
const std::vector<std::string>& scenario_ids();

/// Scratch-folder helpers shared by the probes and the scenarios.
void write(const std::filesystem::path& p, const std::string& text);
/// A PEER AT2 text: three header lines, `npts_dt` ("NPTS=  4, DT= 0.02 SEC"), then `data`.
std::string at2(const std::string& npts_dt, const std::string& data);
/// A valid AT2 record of `n` samples at dt = 0.02 s (a decaying sine, units of g).
std::string good_at2(std::size_t n);
/// A small study: one 1 m box at 50 %, one synthetic motion of `motion_s` seconds, 2D SPH at dx = 0.1 m
/// over `window_s`, no plots and no damping check; `extra` is appended (more sections).
std::string tiny_study(double window_s, double motion_s, const std::string& extra = "");

}  // namespace slosh::test
