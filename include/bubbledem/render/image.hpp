#pragma once
// An 8-bit RGB raster, top row first: what the renderer produces and the PNG writer takes.
#include <cstdint>
#include <string>
#include <vector>

namespace bubbledem::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});
  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb c);  // ignores pixels outside the image
  // Pastes `src` with its top-left corner at (x, y), clipped.
  void blit(const Image& src, int x, int y);
  // Box-filter reduction by an integer factor (supersampling antialiasing).
  Image downsampled(int factor) const;
};

// PNG through libpng; write_png writes through a temporary file and a rename.
void write_png(const Image& img, const std::string& path);
// Throws InputError when the file is missing or not a PNG; converts any PNG to 8-bit RGB.
Image read_png(const std::string& path);

}  // namespace bubbledem::render
