// All-or-nothing output files: write to a temporary name in the same folder, then rename.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

namespace tiltwing {

/// Failure to write an output file; the message names the file and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output file that appears under its final name only when commit() succeeds.
/// Destroyed without commit(), it removes its temporary file.
class AtomicFile {
 public:
  /// Opens `path`'s temporary sibling for writing; throws OutputError if that is impossible.
  explicit AtomicFile(std::string path, bool binary = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& tempPath() const { return tmp_; }
  /// Flushes, checks for write errors (e.g. a full disk) and renames into place.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool done_ = false;
};

/// Writes `text` to `path` atomically.
void writeFileAtomic(const std::string& path, const std::string& text);

/// Renames a finished temporary file into place; throws OutputError on failure.
void commitRename(const std::string& tmp, const std::string& path);

/// Creates `dir` (and parents) if needed and checks that it is writable; throws OutputError.
void ensureOutputDir(const std::string& dir);

}  // namespace tiltwing
