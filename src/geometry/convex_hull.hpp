#pragma once
// Convex hull of a point set in double precision (Debian's Qhull), as an outward triangle mesh.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace bubbledem::geometry {

// The hull's vertices (a subset of `points`, bit-identical) and triangles, counter-clockwise
// seen from outside; Qhull's merged (coplanar within round-off) facets come out triangulated;
// `polygons` is left empty. Throws bubbledem::InputError naming `source` when the points are
// fewer than four, not finite, all coplanar (a flat or degenerate hull), or when Qhull fails
// (with Qhull's message). Writes nothing to stdout or stderr.
TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& source);

}  // namespace bubbledem::geometry
