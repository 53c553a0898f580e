#pragma once
// The meshes shipped in assets/meshes (BUBBLEDEM_ASSET_DIR).
#include <string>
#include <vector>

namespace bubbledem::geometry {

std::string asset_dir();
// Stems of the shipped *.obj files, sorted ("cube", "irregular-a", ...).
std::vector<std::string> shipped_shape_names();
// The path of a shipped mesh, or "" when `name` is not one.
std::string shipped_shape_path(const std::string& name);

}  // namespace bubbledem::geometry
