#include "render/compose.hpp"

#include <algorithm>
#include <stdexcept>

#include "render/bitmap_font.hpp"

namespace bubbledem::render {
namespace {

int font_scale(const GridLayout& layout, int panel_h) {
  return layout.font_scale > 0 ? layout.font_scale : std::max(1, panel_h / 150);
}

// A white box behind the text so the letters stay readable over the scene.
void draw_label(Image& img, int x, int y, const std::string& text, int scale, Rgb color) {
  if (text.empty()) return;
  const int pad = scale;
  for (int yy = y - pad; yy < y + text_height(scale) + pad; ++yy)
    for (int xx = x - pad; xx < x + text_width(text, scale) + pad; ++xx)
      img.set(xx, yy, {255, 255, 255});
  draw_text(img, x, y, text, scale, color);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    if (end > start) out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

std::pair<int, int> panel_origin(int i, int w, int h, const GridLayout& layout) {
  const int col = i % layout.columns, row = i / layout.columns;
  return {layout.gap_px + col * (w + layout.gap_px), layout.gap_px + row * (h + layout.gap_px)};
}

Image compose_grid(const std::vector<Panel>& panels, const GridLayout& layout) {
  if (panels.empty()) throw std::invalid_argument("compose_grid: no panels");
  const int w = panels[0].image.width, h = panels[0].image.height;
  for (const auto& p : panels)
    if (p.image.width != w || p.image.height != h)
      throw std::invalid_argument("compose_grid: panels differ in size");
  const int n = int(panels.size()), cols = std::min(layout.columns, n);
  const int rows = (n + layout.columns - 1) / layout.columns;
  Image out(layout.gap_px + cols * (w + layout.gap_px), layout.gap_px + rows * (h + layout.gap_px),
            layout.background);
  const int s = font_scale(layout, h);
  for (int i = 0; i < n; ++i) {
    const auto [x, y] = panel_origin(i, w, h, layout);
    out.blit(panels[i].image, x, y);
    draw_label(out, x + 3 * s, y + 3 * s, panels[i].label, s + 1, {0, 0, 0});
    int line_y = y + 6 * s + text_height(s + 1);
    for (const auto& line : lines(panels[i].caption)) {
      draw_label(out, x + 3 * s, line_y, line, s, {40, 40, 40});
      line_y += text_height(s) + 3 * s;
    }
  }
  return out;
}

}  // namespace bubbledem::render
