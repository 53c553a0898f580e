#pragma once
// A tiny built-in 5x7 bitmap font for panel letters and captions (no font files needed).
#include <string>

#include "bubbledem/render/image.hpp"

namespace bubbledem::render {

// Width and height in pixels of `text` drawn at `scale` (each font pixel a scale x scale block).
int text_width(const std::string& text, int scale);
int text_height(int scale);
// Draws `text` with its top-left corner at (x, y). Characters the font lacks are drawn as '?'.
void draw_text(Image& img, int x, int y, const std::string& text, int scale, Rgb color);

}  // namespace bubbledem::render
