#pragma once
// A convex hull moved to its principal frame and scaled to a volume-equivalent diameter.
#include "geometry/mesh.hpp"

namespace bubbledem::geometry {

// x' = R^T (x - c): centre of mass at the origin, principal axes (principal_frame order and
// signs) along x, y, z, so the inertia tensor is diagonal with ascending moments.
TriangleMesh to_principal_frame(const TriangleMesh& hull);

// Multiplies every vertex by `factor`.
void scale_mesh(TriangleMesh& mesh, double factor);

// The factor that brings a solid of volume `volume` to volume-equivalent diameter `diameter`.
double scale_to_diameter(double volume, double diameter);

}  // namespace bubbledem::geometry
