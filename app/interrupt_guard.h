// Clean interruption of a long command: on SIGINT or SIGTERM, remove the temporaries of the files
// being written, leave a summary that says where the run stopped, and exit with code 130.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tiltwing {

/// While alive, SIGINT and SIGTERM are handled by a watcher thread (not an async signal handler),
/// so the cleanup may allocate and write files. Construct it before any other thread exists: the
/// signals are blocked in the constructing thread, and threads started later inherit that.
class InterruptGuard {
 public:
  /// `temporaries` are removed on interruption (the "PATH.tmp.PID" names of atomic writes).
  explicit InterruptGuard(std::vector<std::string> temporaries);
  /// Stops the watcher and restores the signal handling; a signal that arrived meanwhile is then delivered.
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The file to write (atomically) with `text` if the run is interrupted from now on; empty: none.
  void setLastWords(const std::string& path, const std::string& text);

  /// Runs `fn` with interruption deferred until it returns: for writes that the cleanup would
  /// race with (the same file's temporary). `fn` may call setLastWords().
  void deferred(const std::function<void()>& fn);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiltwing
