#pragma once
// A triangle mesh as loaded from a file: unique vertex positions and index triangles.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace bubbledem::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  // Optional planar polygon faces (outward, counter-clockwise loops), e.g. from a generator;
  // when present, write_obj writes these instead of the triangles.
  std::vector<std::vector<int>> polygons;
};

// Reads any format assimp understands (OBJ, STL, PLY, ...), bakes node transforms, merges
// vertices with bit-identical positions and keeps the triangles. Throws bubbledem::InputError
// naming the file when it is missing, empty, unreadable, holds no vertices, or holds a
// non-finite coordinate.
TriangleMesh load_triangle_mesh(const std::string& path);

// True when every edge is shared by exactly two triangles that traverse it in opposite
// directions (a closed, consistently oriented 2-manifold).
bool is_closed(const TriangleMesh& mesh);

// Writes a mesh as Wavefront OBJ (polygons if present, else triangles) with fixed precision,
// so the same mesh gives the same bytes. `header` lines are written as '#' comments.
void write_obj(const std::string& path, const TriangleMesh& mesh,
               const std::vector<std::string>& header, int decimals = 6);

}  // namespace bubbledem::geometry
