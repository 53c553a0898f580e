#pragma once
// capture_map.png: the release plane seen from above, captured releases coloured by their
// collision angle, the rest grey; the bubble's outline and the paper's R_c circle drawn over
// it; a colour bar and a legend.
#include <string>

#include "bubbledem/run/capture_map.hpp"
#include "bubbledem/render/image.hpp"

namespace bubbledem::render {

Image capture_map_image(const CaptureMap& m, const std::string& title);

}  // namespace bubbledem::render
