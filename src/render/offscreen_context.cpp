#include "render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace bubbledem::render {

OffscreenContext::OffscreenContext(int width, int height)
    : width_(width), height_(height), buffer_(size_t(width) * height * 4) {
  if (width <= 0 || height <= 0) throw std::runtime_error("OSMesa: image size must be positive");
  // RGBA, 24-bit depth buffer, no stencil or accumulation buffer, no shared context.
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create an off-screen context");
  ctx_ = ctx;
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                             std::to_string(height) + " buffer (too large?)");
  }
}

OffscreenContext::~OffscreenContext() { OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_)); }

Image OffscreenContext::read_pixels() const {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(ctx_), const_cast<std::uint8_t*>(buffer_.data()),
                    GL_UNSIGNED_BYTE, width_, height_);
  glFinish();
  Image img(width_, height_);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = buffer_.data() + size_t(height_ - 1 - y) * width_ * 4;
    for (int x = 0; x < width_; ++x) img.set(x, y, {row[4 * x], row[4 * x + 1], row[4 * x + 2]});
  }
  return img;
}

}  // namespace bubbledem::render
