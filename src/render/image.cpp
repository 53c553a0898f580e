#include "bubbledem/render/image.hpp"

#include <stdexcept>

namespace bubbledem::render {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(size_t(w) * h * 3) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("Image: size must be positive");
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Rgb Image::at(int x, int y) const {
  const size_t i = (size_t(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const size_t i = (size_t(y) * width + x) * 3;
  rgb[i] = c.r;
  rgb[i + 1] = c.g;
  rgb[i + 2] = c.b;
}

void Image::blit(const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) set(x0 + x, y0 + y, src.at(x, y));
}

Image Image::downsampled(int f) const {
  if (f <= 1) return *this;
  Image out(width / f, height / f);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (int dy = 0; dy < f; ++dy)
        for (int dx = 0; dx < f; ++dx) {
          const Rgb c = at(x * f + dx, y * f + dy);
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
        }
      const unsigned n = unsigned(f * f);
      out.set(x, y, {std::uint8_t((sum[0] + n / 2) / n), std::uint8_t((sum[1] + n / 2) / n),
                     std::uint8_t((sum[2] + n / 2) / n)});
    }
  return out;
}

}  // namespace bubbledem::render
