#include "app/interrupt_guard.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <mutex>
#include <thread>

#include <pthread.h>
#include <unistd.h>

#include "app/exit_codes.h"
#include "planner/atomic_file.h"

namespace tiltwing {

namespace {

// the one process-wide piece signals force on us: a lock-free flag set by the fallback handler
std::atomic<int> g_caught{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal flag must be lock-free");

// threads that libraries started before the guard (e.g. a BLAS pool) do not block the signals;
// when the kernel picks one of them, this handler only records the signal for the watcher
extern "C" void recordSignal(int sig) { g_caught.store(sig); }

}  // namespace

struct InterruptGuard::Impl {
  std::vector<std::string> temporaries;
  std::recursive_mutex mu;  // guards path and text; held by deferred() so the cleanup waits
  std::string path, text;
  sigset_t set{}, old_mask{};
  struct sigaction old_int {}, old_term {};
  std::atomic<bool> stop{false};
  std::thread watcher;

  void watch() {
    while (!stop.load()) {
      const timespec poll = {0, 100 * 1000 * 1000};
      int sig = sigtimedwait(&set, nullptr, &poll);
      if (sig <= 0) sig = g_caught.load();
      if (sig > 0) cleanUpAndExit(sig);
    }
  }

  [[noreturn]] void cleanUpAndExit(int sig) {
    std::lock_guard<std::recursive_mutex> lock(mu);  // never released: the process ends here
    std::fprintf(stderr, "\ntiltwing: %s received: stopping; partial files removed, complete ones kept\n",
                 sig == SIGINT ? "SIGINT" : "SIGTERM");
    for (const std::string& t : temporaries) ::unlink(t.c_str());
    if (!path.empty()) {
      try {
        writeFileAtomic(path, text);
        std::fprintf(stderr, "tiltwing: %s records where the run stopped\n", path.c_str());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "tiltwing: could not write %s: %s\n", path.c_str(), e.what());
      }
    }
    std::fflush(stderr);
    ::_exit(kExitInterrupted);
  }
};

InterruptGuard::InterruptGuard(std::vector<std::string> temporaries) : impl_(std::make_unique<Impl>()) {
  impl_->temporaries = std::move(temporaries);
  g_caught.store(0);
  sigemptyset(&impl_->set);
  sigaddset(&impl_->set, SIGINT);
  sigaddset(&impl_->set, SIGTERM);
  struct sigaction sa {};
  sa.sa_handler = recordSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &impl_->old_int);
  sigaction(SIGTERM, &sa, &impl_->old_term);
  pthread_sigmask(SIG_BLOCK, &impl_->set, &impl_->old_mask);
  impl_->watcher = std::thread([this] { impl_->watch(); });
}

InterruptGuard::~InterruptGuard() {
  impl_->stop.store(true);
  impl_->watcher.join();
  // the old dispositions first, so a signal pending in the mask is not lost to recordSignal
  sigaction(SIGINT, &impl_->old_int, nullptr);
  sigaction(SIGTERM, &impl_->old_term, nullptr);
  pthread_sigmask(SIG_SETMASK, &impl_->old_mask, nullptr);
  if (const int sig = g_caught.exchange(0)) std::raise(sig);
}

void InterruptGuard::setLastWords(const std::string& path, const std::string& text) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mu);
  impl_->path = path;
  impl_->text = text;
}

void InterruptGuard::deferred(const std::function<void()>& fn) {
  std::lock_guard<std::recursive_mutex> lock(impl_->mu);
  fn();
}

}  // namespace tiltwing
