// Task claims: fcntl open-file-description locks on OUT/.tasks/<id>.lock (see claim.hpp).
#include "claim.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace slosh::pipeline::detail {

nlohmann::json this_process() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "unknown");
  return {{"host", std::string(host)}, {"pid", static_cast<long>(::getpid())}};
}

namespace {

// F_OFD_SETLK (Linux 3.15): the lock belongs to this open file, not the process, so threads of one
// process do not share it; older kernels answer EINVAL and get a process-wide POSIX lock instead.
int lock_once(int fd) {
  struct flock fl {};
  fl.l_type = F_WRLCK;
  fl.l_whence = SEEK_SET;
#ifdef F_OFD_SETLK
  if (::fcntl(fd, F_OFD_SETLK, &fl) == 0) return 0;
  if (errno != EINVAL) return -1;
#endif
  return ::fcntl(fd, F_SETLK, &fl);
}

std::string read_all(int fd) {
  std::string s;
  char buf[512];
  ssize_t n = 0;
  off_t off = 0;
  while ((n = ::pread(fd, buf, sizeof buf, off)) > 0) {
    s.append(buf, static_cast<std::size_t>(n));
    off += n;
  }
  return s;
}

}  // namespace

Claim Claim::try_acquire(const std::filesystem::path& lock_file, const nlohmann::json& owner) {
  Claim c;
  c.fd_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (c.fd_ < 0) {
    c.state_ = State::Unsupported;
    c.error_ = lock_file.string() + ": " + std::strerror(errno);
    return c;
  }
  if (lock_once(c.fd_) == 0) {
    c.state_ = State::Held;
    const std::string text = owner.dump() + "\n";
    if (::ftruncate(c.fd_, 0) != 0 || ::pwrite(c.fd_, text.data(), text.size(), 0) < 0) {
      // The lock holds all the same; only the note of who holds it is missing.
    }
    return c;
  }
  const int err = errno;
  if (err == EACCES || err == EAGAIN) {
    c.state_ = State::Busy;
    c.holder_ = read_all(c.fd_);
    while (!c.holder_.empty() && (c.holder_.back() == '\n' || c.holder_.back() == '\r')) c.holder_.pop_back();
    if (c.holder_.empty()) c.holder_ = "another process";
  } else {
    c.state_ = State::Unsupported;  // ENOLCK, ENOSYS, EOPNOTSUPP: e.g. Lustre mounted without -o flock
    c.error_ = lock_file.string() + ": file locks unsupported (" + std::strerror(err) + ")";
  }
  ::close(c.fd_);
  c.fd_ = -1;
  return c;
}

Claim::Claim(Claim&& other) noexcept
    : fd_(other.fd_),
      state_(other.state_),
      holder_(std::move(other.holder_)),
      error_(std::move(other.error_)) {
  other.fd_ = -1;
}

Claim& Claim::operator=(Claim&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    state_ = other.state_;
    holder_ = std::move(other.holder_);
    error_ = std::move(other.error_);
  }
  return *this;
}

Claim::~Claim() { release(); }

void Claim::release() {
  if (fd_ < 0) return;
  if (::ftruncate(fd_, 0) != 0) {
    // Only the holder note stays behind; closing releases the lock regardless.
  }
  ::close(fd_);  // releases the lock
  fd_ = -1;
}

}  // namespace slosh::pipeline::detail
