#pragma once
// Running the slosh executable from a test as a user would: a command line, stdout and stderr captured in
// files, the exit status; or started in the background to be signalled (SIGINT, SIGTERM, SIGKILL).
// SLOSH_BIN is the executable's path (a compile definition of the test).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

namespace slosh::test {

/// `SLOSH_BIN ARGS > OUT 2> ERR` under `timeout TIMEOUT_S` (a hang fails the test instead of blocking
/// ctest). Returns the exit status (128 + N for a signal, 124 for the timeout).
inline int run_slosh(const std::string& args, const std::filesystem::path& out,
                     const std::filesystem::path& err, int timeout_s = 300) {
  const std::string cmd = "timeout " + std::to_string(timeout_s) + " '" + std::string(SLOSH_BIN) + "' " +
                          args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
}

/// Starts slosh in the background (no timeout); returns its process id.
inline pid_t start_slosh(const std::string& args, const std::filesystem::path& out,
                         const std::filesystem::path& err) {
  const std::string cmd =
      "exec '" + std::string(SLOSH_BIN) + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  return pid;
}

/// Waits for a started process; its exit status (128 + N when killed by signal N).
inline int wait_slosh(pid_t pid) {
  int st = 0;
  ::waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/// Polls `ready` every 20 ms for up to `limit`; whether it became true.
inline bool wait_until(const std::function<bool()>& ready,
                       std::chrono::seconds limit = std::chrono::seconds(120)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace slosh::test
