#pragma once
// An OSMesa off-screen OpenGL context with an RGBA colour buffer and a depth buffer: no
// display, so rendering runs on clusters and in CI.
#include <cstdint>
#include <vector>

#include "bubbledem/render/image.hpp"

namespace bubbledem::render {

class OffscreenContext {
 public:
  // Throws std::runtime_error if OSMesa cannot create the context.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for GL to finish and returns the colour buffer, top row first.
  Image read_pixels() const;

 private:
  void* ctx_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<std::uint8_t> buffer_;  // RGBA, bottom row first
};

}  // namespace bubbledem::render
