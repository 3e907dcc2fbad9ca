#include "common/output_lock.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "common/atomic_file.h"
#include "common/cancellation.h"

namespace tiltwing {

OutputLock::OutputLock(const std::string& dir, bool wait) {
  // the folder itself is the lock file: nothing extra appears in it, and no stale lock file can
  // outlive a killed run (the kernel drops a flock with the last descriptor)
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) throw OutputError(dir + ": cannot open the output folder to lock it: " + std::strerror(errno));
  bool told = false;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (err == EINTR) continue;
    if (err != EWOULDBLOCK) {
      ::close(fd_);
      throw OutputError(dir + ": cannot lock the output folder: " + std::strerror(err));
    }
    if (!wait) {
      ::close(fd_);
      throw OutputError(dir + ": another tiltwing command is writing into this output folder (it holds its lock); "
                              "wait for it to finish, pass --wait, or choose another --out");
    }
    if (!told) {
      std::cerr << "[lock] waiting for the other tiltwing command writing into " << dir << std::endl;
      told = true;
    }
    // polled rather than a blocking flock: SIGINT must still end the wait (the handler uses SA_RESTART)
    try {
      throwIfCancelled("the wait for the output folder's lock");
    } catch (...) {
      ::close(fd_);
      throw;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace tiltwing
