#pragma once
// Internal: the exclusive claim on a task's stamp (dag.hpp, "Claims"), and where this process runs.
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace slosh::pipeline::detail {

/// {"host": gethostname(), "pid": getpid()}.
nlohmann::json this_process();

/// An exclusive lock on a lock file, held until destruction. The lock is an open-file-description fcntl
/// lock (F_OFD_SETLK; POSIX F_SETLK where the kernel lacks it): the kernel drops it when the holder exits
/// or is killed, so a claim never outlives its process. The file itself stays (empty) for the next claim.
class Claim {
 public:
  enum class State { Held, Busy, Unsupported };
  /// Tries once. Held: the claim is ours (the file then names `owner`). Busy: another process holds it
  /// (`holder` says who, as that process wrote it). Unsupported: the file system has no locks (a warning).
  static Claim try_acquire(const std::filesystem::path& lock_file, const nlohmann::json& owner);
  Claim(Claim&& other) noexcept;
  Claim& operator=(Claim&& other) noexcept;
  Claim(const Claim&) = delete;
  ~Claim();
  State state() const { return state_; }
  const std::string& holder() const { return holder_; }
  const std::string& error() const { return error_; }

 private:
  Claim() = default;
  void release();
  int fd_ = -1;
  State state_ = State::Busy;
  std::string holder_, error_;
};

}  // namespace slosh::pipeline::detail
