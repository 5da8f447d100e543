#pragma once
// Exceptions for bad input and I/O. Invariant checks in hot loops use SLOSH_CHECK.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace slosh {

/// Bad user input: a malformed file, an unknown key, a value out of range. The message names the
/// file, line or key; the CLI prints it and exits non-zero.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A failure reading or writing a file.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical failure detected at run time (instability, non-convergence).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "file:line: message" (line 0 omits the line).
inline std::string where(const std::string& file, std::size_t line, const std::string& msg) {
  if (line == 0) return fmt::format("{}: {}", file, msg);
  return fmt::format("{}:{}: {}", file, line, msg);
}

}  // namespace slosh

// Invariant check (kept in release builds: cheap, and silent corruption is worse than a stop).
#define SLOSH_CHECK(cond, msg)                                                                            \
  do {                                                                                                    \
    if (!(cond)) {                                                                                        \
      std::fprintf(stderr, "slosh: internal check failed at %s:%d: %s (%s)\n", __FILE__, __LINE__, #cond, \
                   msg);                                                                                  \
      std::abort();                                                                                       \
    }                                                                                                     \
  } while (0)
