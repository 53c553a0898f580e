#pragma once
// Multi-panel figures: panels on a grid, each with a letter and a caption drawn on it.
#include <string>
#include <vector>

#include "bubbledem/render/image.hpp"

namespace bubbledem::render {

struct Panel {
  Image image;
  std::string label;    // "(a)"
  std::string caption;  // drawn below the label; lines separated by '\n'
};

struct GridLayout {
  int columns = 4;
  int gap_px = 6;          // between panels and around the figure
  Rgb background{255, 255, 255};
  int font_scale = 0;      // 0: chosen from the panel size
};

// All panels must have the same size. The figure is columns x ceil(n / columns) panels.
Image compose_grid(const std::vector<Panel>& panels, const GridLayout& layout);

// Where panel i's top-left corner lands in compose_grid's output.
std::pair<int, int> panel_origin(int i, int panel_w, int panel_h, const GridLayout& layout);

}  // namespace bubbledem::render
