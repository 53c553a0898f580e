// PNG files through libpng's simplified API (png_image), which handles every PNG flavour.
#include <png.h>

#include <cstdio>

#include "bubbledem/error.hpp"
#include "bubbledem/base/files.hpp"
#include "bubbledem/render/image.hpp"

namespace bubbledem::render {

void write_png(const Image& img, const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(img.width);
  png.height = png_uint_32(img.height);
  png.format = PNG_FORMAT_RGB;
  // Encode in memory, then write through the project's atomic writer.
  png_alloc_size_t size = 0;
  std::string bytes;
  if (png_image_write_to_memory(&png, nullptr, &size, 0, img.rgb.data(), 0, nullptr)) {
    bytes.resize(size);
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, img.rgb.data(), 0, nullptr))
      size = 0;
  }
  if (size == 0) throw InputError(path + ": cannot encode PNG: " + png.message);
  bytes.resize(size);
  io::write_file_atomic(path, bytes);
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw InputError(path + ": cannot read PNG: " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image img(int(png.width), int(png.height));
  if (!png_image_finish_read(&png, nullptr, img.rgb.data(), 0, nullptr)) {
    png_image_free(&png);
    throw InputError(path + ": corrupt PNG: " + png.message);
  }
  return img;
}

}  // namespace bubbledem::render
