#include "common/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

namespace tiltwing {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(std::string path, bool binary) : path_(std::move(path)) {
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
  if (!out_) throw OutputError(path_ + ": cannot open for writing: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!done_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::remove(tmp_.c_str());
    done_ = true;
    throw OutputError(path_ + ": write failed (disk full or I/O error)");
  }
  commitRename(tmp_, path_);
  done_ = true;
}

void commitRename(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw OutputError(path + ": cannot move into place: " + why);
  }
}

void writeFileAtomic(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

void ensureOutputDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw OutputError(dir + ": cannot create output folder: " + ec.message());
  if (!fs::is_directory(dir)) throw OutputError(dir + ": output path exists and is not a folder");
  if (::access(dir.c_str(), W_OK) != 0) throw OutputError(dir + ": output folder is not writable");
}

}  // namespace tiltwing
