#include "common/text_file.h"

#include <filesystem>
#include <fstream>

#include "common/format.h"

namespace tiltwing {

namespace fs = std::filesystem;

void stripUtf8Bom(std::string* text) {
  if (text->compare(0, 3, "\xEF\xBB\xBF") == 0) text->erase(0, 3);
}

TextFileStatus readTextFile(const std::string& path, std::size_t max_bytes, std::string* text) {
  // error codes throughout: an over-long name is bad input, not an exception
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return TextFileStatus::Missing;
  if (!fs::is_regular_file(st)) return TextFileStatus::NotRegular;
  const auto size = fs::file_size(path, ec);
  if (ec) return TextFileStatus::ReadFailed;
  if (size > max_bytes) return TextFileStatus::TooLarge;
  std::ifstream in(path, std::ios::binary);
  if (!in) return TextFileStatus::ReadFailed;
  // read one byte past the bound: the file may have grown since it was measured
  std::string buf(static_cast<size_t>(size) + 1, '\0');
  in.read(&buf[0], static_cast<std::streamsize>(buf.size()));
  if (in.bad()) return TextFileStatus::ReadFailed;
  buf.resize(static_cast<size_t>(in.gcount()));
  if (buf.size() > max_bytes) return TextFileStatus::TooLarge;
  stripUtf8Bom(&buf);
  *text = std::move(buf);
  return TextFileStatus::Ok;
}

std::string describe(TextFileStatus status, std::size_t max_bytes) {
  switch (status) {
    case TextFileStatus::Ok: return "was read";
    case TextFileStatus::Missing: return "does not exist";
    case TextFileStatus::NotRegular: return "is not a regular file";
    case TextFileStatus::TooLarge:
      return max_bytes >= (1u << 20) && max_bytes % (1u << 20) == 0
                 ? strprintf("is larger than %zu MiB, the limit for this file", max_bytes >> 20)
                 : strprintf("is larger than %zu bytes, the limit for this file", max_bytes);
    case TextFileStatus::ReadFailed: return "cannot be read";
  }
  return "cannot be read";
}

}  // namespace tiltwing
