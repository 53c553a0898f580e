// PNG files through libpng's simplified API (png_image), which handles every PNG flavour.
#include <png.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "bubbledem/error.hpp"
#include "bubbledem/render/image.hpp"

namespace bubbledem::render {

void write_png(const Image& img, const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(img.width);
  png.height = png_uint_32(img.height);
  png.format = PNG_FORMAT_RGB;
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  if (!png_image_write_to_file(&png, tmp.c_str(), 0, img.rgb.data(), 0, nullptr)) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write PNG: " + png.message);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot rename into place: " + ec.message());
  }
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
