// Long C++ work (planning, simulation, rendering, a batch) from Python: run on a worker thread with
// the GIL released, while the calling thread polls Python's signal handlers, so that Ctrl-C stops it
// through common/cancellation.h (the work unwinds, removing its temporaries) and raises
// KeyboardInterrupt. A Python controller called by the work takes the GIL on the worker thread.
#pragma once

#include <functional>
#include <optional>
#include <utility>

namespace tiltwing::python {

/// Runs `work` as described above; call with the GIL held. Rethrows the work's exception.
void runInterruptible(const std::function<void()>& work);

/// runInterruptible for work with a result.
template <class F>
auto runInterruptibleFor(F&& work) -> decltype(work()) {
  std::optional<decltype(work())> out;
  runInterruptible([&] { out.emplace(work()); });
  return std::move(*out);
}

}  // namespace tiltwing::python
