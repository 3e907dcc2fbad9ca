// Cooperative cancellation: a process-wide flag that a signal handler sets (app/main.cpp) and that
// the long loops poll (IPOPT's iterations, P1's rounds, the simulator's steps, the video's frames,
// the batch's samples). A stop unwinds by exception, so every AtomicFile removes its temporary.
#pragma once

#include <string>

namespace tiltwing {

/// Thrown when a stop was requested. Deliberately not a std::exception (like boost's
/// thread_interrupted): handlers that turn unexpected std::exceptions into "internal error" must
/// let it through to the command's top level, which reports "interrupted" (exit code 130).
class Cancelled {
 public:
  /// `where` names what was stopped, e.g. "P2 tube program (outer 1, inner 2)".
  explicit Cancelled(std::string where) : where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

/// Requests a stop; `signal` is remembered for the message (0: not a signal). Async-signal-safe.
void requestCancel(int signal = 0) noexcept;

/// True once a stop was requested. Lock-free and cheap enough for every iteration of a hot loop.
bool cancelRequested() noexcept;

/// The signal passed to requestCancel(), or 0.
int cancelSignal() noexcept;

/// Throws Cancelled(where) if a stop was requested.
void throwIfCancelled(const char* where);

/// " by SIGINT" for the signals that request a stop (INT, TERM, HUP, PIPE), "" for 0 or another.
const char* bySignal(int signal) noexcept;

/// Clears the flag; for tests (a stopped command is never resumed).
void resetCancel() noexcept;

}  // namespace tiltwing
