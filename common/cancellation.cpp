#include "common/cancellation.h"

#include <atomic>
#include <csignal>

namespace tiltwing {

namespace {
// the one process-wide flag: a signal handler may only touch lock-free atomics
std::atomic<int> g_requested{0};
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the cancellation flag must be lock-free");
}  // namespace

void requestCancel(int signal) noexcept {
  g_signal.store(signal, std::memory_order_relaxed);
  g_requested.store(1, std::memory_order_release);
}

bool cancelRequested() noexcept { return g_requested.load(std::memory_order_acquire) != 0; }

int cancelSignal() noexcept { return g_signal.load(std::memory_order_relaxed); }

void throwIfCancelled(const char* where) {
  if (cancelRequested()) throw Cancelled(where);
}

const char* bySignal(int signal) noexcept {
  switch (signal) {
    case SIGINT: return " by SIGINT";
    case SIGTERM: return " by SIGTERM";
    case SIGHUP: return " by SIGHUP";
    case SIGPIPE: return " by SIGPIPE (the reader of its output went away)";
    default: return "";
  }
}

void resetCancel() noexcept {
  g_requested.store(0, std::memory_order_release);
  g_signal.store(0, std::memory_order_relaxed);
}

}  // namespace tiltwing
