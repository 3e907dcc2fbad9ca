// One writer per output folder: an exclusive flock(2) on the folder itself, held for a command's life.
#pragma once

#include <string>

namespace tiltwing {

/// An exclusive advisory lock on an output folder; released when destroyed (or when the process
/// ends, however it ends, so a killed run never leaves a stale lock). Readers take no lock.
class OutputLock {
 public:
  /// Locks the existing folder `dir`. If another process holds it: with `wait`, polls until it is
  /// free (a stop request ends the wait with Cancelled); without, throws OutputError naming `dir`.
  OutputLock(const std::string& dir, bool wait);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace tiltwing
