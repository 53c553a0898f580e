#pragma once
// The project's former Quickhull, for tools/bench_convex_hull only: the library's hull is
// geometry::convex_hull, by Qhull (docs/shapes.md, "The convex hull: Qhull").
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace bubbledem::tools {

// As geometry::convex_hull: the hull's vertices (a subset of `points`, bit-identical) and
// triangles, counter-clockwise seen from outside. Throws bubbledem::InputError naming
// `source` when the points are fewer than four, or all coplanar.
geometry::TriangleMesh quickhull_convex_hull(const std::vector<Eigen::Vector3d>& points,
                                             const std::string& source);

}  // namespace bubbledem::tools
