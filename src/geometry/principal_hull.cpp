#include "geometry/principal_hull.hpp"

#include <cmath>
#include <numbers>

#include "geometry/mass_properties.hpp"
#include "geometry/principal_frame.hpp"

namespace bubbledem::geometry {

TriangleMesh to_principal_frame(const TriangleMesh& hull) {
  const MassProperties mp = mass_properties(hull);
  TriangleMesh out = hull;
  for (auto& v : out.vertices) v -= mp.centroid;
  const PrincipalFrame frame = principal_frame(mp.inertia, out.vertices);
  for (auto& v : out.vertices) v = frame.axes.transpose() * v;
  return out;
}

void scale_mesh(TriangleMesh& mesh, double factor) {
  for (auto& v : mesh.vertices) v *= factor;
}

double scale_to_diameter(double volume, double diameter) {
  // V_target = pi d^3 / 6; lengths scale by the cube root of the volume ratio.
  return std::cbrt(std::numbers::pi * diameter * diameter * diameter / 6 / volume);
}

}  // namespace bubbledem::geometry
