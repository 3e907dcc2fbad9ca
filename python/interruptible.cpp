#include "python/interruptible.h"

#include <chrono>
#include <condition_variable>
#include <csignal>
#include <exception>
#include <mutex>
#include <thread>

#include <pybind11/pybind11.h>

#include "common/cancellation.h"

namespace tiltwing::python {

namespace py = pybind11;

void runInterruptible(const std::function<void()>& work) {
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mu);
    done = true;
    cv.notify_all();
  });

  // the signal's exception (KeyboardInterrupt), fetched at once and raised after the work has unwound
  std::optional<py::error_already_set> interrupt;
  for (;;) {
    bool finished = false;
    {
      py::gil_scoped_release release;
      std::unique_lock<std::mutex> lock(mu);
      finished = cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; });
    }
    if (finished) break;
    // Python runs its signal handlers only on the main thread, and only when asked to
    if (!interrupt && PyErr_CheckSignals() != 0) {
      interrupt.emplace();
      requestCancel(SIGINT);
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (interrupt) {
    resetCancel();  // the next call starts afresh
    throw std::move(*interrupt);
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace tiltwing::python
