// PNG output through libpng, written atomically.
#pragma once

#include <cstdint>
#include <string>

namespace tiltwing {

/// Writes an RGB24 image (rows top-down, or bottom-up as read from OpenGL) to `path` atomically;
/// throws OutputError on failure (including a full disk).
void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height, bool bottom_up = false);

}  // namespace tiltwing
