#pragma once
// Convex hull of a point set in double precision (Quickhull), as an outward triangle mesh.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "bubbledem/geometry/mesh.hpp"

namespace bubbledem::geometry {

// The hull's vertices (a subset of `points`, bit-identical) and triangles, counter-clockwise
// seen from outside; coplanar faces come out triangulated; `polygons` is left empty. Throws bubbledem::InputError naming `source`
// when the points are fewer than four, or all coplanar (a flat or degenerate hull).
TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& source);

}  // namespace bubbledem::geometry
