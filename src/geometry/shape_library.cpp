#include "bubbledem/geometry/shape_library.hpp"

#include <algorithm>
#include <filesystem>

namespace bubbledem::geometry {

std::string asset_dir() { return BUBBLEDEM_ASSET_DIR; }

std::vector<std::string> shipped_shape_names() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(asset_dir(), ec))
    if (entry.is_regular_file() && entry.path().extension() == ".obj")
      names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string shipped_shape_path(const std::string& name) {
  namespace fs = std::filesystem;
  if (name.empty() || name.find('/') != std::string::npos || name.find('.') != std::string::npos)
    return "";
  const fs::path p = fs::path(asset_dir()) / (name + ".obj");
  std::error_code ec;  // a name too long for a file is no shipped shape
  return fs::is_regular_file(p, ec) ? p.string() : "";
}

}  // namespace bubbledem::geometry
