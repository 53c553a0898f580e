// Closedness test: each directed edge must appear once and its reverse once.
#include <cstdint>
#include <unordered_map>

#include "geometry/mesh.hpp"

namespace bubbledem::geometry {

bool is_closed(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  auto key = [](int a, int b) { return (uint64_t(uint32_t(a)) << 32) | uint32_t(b); };
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (++directed[key(t[k], t[(k + 1) % 3])] > 1) return false;  // edge used twice one way
  for (const auto& [edge, count] : directed) {
    const int a = int(edge >> 32), b = int(edge & 0xffffffffu);
    if (!directed.count(key(b, a))) return false;  // a boundary (or flipped) edge
  }
  return true;
}

}  // namespace bubbledem::geometry
