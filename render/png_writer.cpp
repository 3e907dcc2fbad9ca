#include "render/png_writer.h"

#include <cstring>
#include <vector>

#include <png.h>

#include "common/atomic_file.h"

namespace tiltwing {

void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height, bool bottom_up) {
  if (width <= 0 || height <= 0) throw OutputError(path + ": PNG size must be positive");
  // libpng's simplified API: no setjmp, and a negative stride reads the rows bottom-up
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  const png_int_32 stride = (bottom_up ? -1 : 1) * width * 3;
  const void* first = rgb;  // with a negative stride libpng still takes the buffer's start
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, first, stride, nullptr)) {
    throw OutputError(path + ": libpng: " + image.message);
  }
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&image, bytes.data(), &size, 0, first, stride, nullptr)) {
    throw OutputError(path + ": libpng: " + image.message);
  }
  AtomicFile f(path, true);
  f.stream().write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
  f.commit();
}

}  // namespace tiltwing
