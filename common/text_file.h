// Reading a user's text file whole, with a size bound (a 50 MB scenario or /dev/zero must not
// exhaust memory or hang) and without a UTF-8 byte-order mark (editors on Windows write one).
#pragma once

#include <cstddef>
#include <string>

namespace tiltwing {

/// Outcome of readTextFile().
enum class TextFileStatus {
  Ok,
  Missing,     // does not exist (or a component of the path is not a folder, or the name is too long)
  NotRegular,  // a folder, a device, a FIFO
  TooLarge,    // more than max_bytes
  ReadFailed,  // exists but cannot be opened or read (permissions, I/O error)
};

/// Reads the regular file `path` into `*text`, at most `max_bytes`, dropping a leading UTF-8 BOM.
TextFileStatus readTextFile(const std::string& path, std::size_t max_bytes, std::string* text);

/// A short reason for a status that is not Ok ("does not exist", "is larger than 4 MiB", ...).
std::string describe(TextFileStatus status, std::size_t max_bytes);

/// Removes a leading UTF-8 byte-order mark (EF BB BF) from `text`, if there is one.
void stripUtf8Bom(std::string* text);

}  // namespace tiltwing
