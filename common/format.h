// printf-style formatting into a std::string, with no fixed buffer to overflow or truncate.
#pragma once

#include <string>

namespace tiltwing {

/// Formats like std::printf and returns the whole result, however long.
std::string strprintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace tiltwing
