// Descriptors of a mesh file and of its convex hull (see docs/shapes.md for definitions).
#include "bubbledem/geometry/descriptors.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "bubbledem/error.hpp"
#include "geometry/convex_hull.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/principal_hull.hpp"

namespace bubbledem::geometry {
namespace {

// Extents along x, y, z of a hull already in its principal frame, sorted descending.
Eigen::Vector3d sorted_extents(const TriangleMesh& hull) {
  Eigen::Vector3d lo = hull.vertices.front(), hi = lo;
  for (const auto& v : hull.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  Eigen::Vector3d e = hi - lo;
  std::sort(e.data(), e.data() + 3, std::greater<>());
  return e;
}

void describe_input(ShapeDescriptors& d, const TriangleMesh& mesh, double hull_volume) {
  d.vertices = int(mesh.vertices.size());
  d.faces = int(mesh.triangles.size());
  d.closed = is_closed(mesh);
  if (!d.closed) {
    d.convex = false;
    d.hull_volume_ratio = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const double mesh_volume = mass_properties(mesh).volume;
  d.hull_volume_ratio = hull_volume / mesh_volume;
  d.convex = std::abs(mesh_volume - hull_volume) <= 1e-6 * hull_volume;
}

void describe_hull(ShapeDescriptors& d, const TriangleMesh& hull) {
  d.volume = mass_properties(hull).volume;
  d.area = surface_area(hull);
  d.sphericity = geometry::sphericity(d.volume, d.area);
  d.equivalent_diameter = geometry::equivalent_diameter(d.volume);
  const Eigen::Vector3d e = sorted_extents(hull);
  d.length = e[0], d.intermediate = e[1], d.shortest = e[2];
  d.elongation = d.intermediate / d.length;
  d.flatness = d.shortest / d.intermediate;
  d.circumscribed_radius = 0;
  for (const auto& v : hull.vertices) d.circumscribed_radius = std::max(d.circumscribed_radius, v.norm());
}

}  // namespace

ShapeDescriptors describe_mesh(const std::string& path, std::optional<double> diameter) {
  if (diameter && !(*diameter > 0 && std::isfinite(*diameter)))
    throw InputError(fmt::format("diameter must be positive and finite, got {}", *diameter));
  const TriangleMesh mesh = load_triangle_mesh(path);
  TriangleMesh hull = to_principal_frame(convex_hull(mesh.vertices, path));
  ShapeDescriptors d;
  d.file = path;
  describe_input(d, mesh, mass_properties(hull).volume);
  if (diameter) {
    d.scale = scale_to_diameter(mass_properties(hull).volume, *diameter);
    scale_mesh(hull, d.scale);
  }
  describe_hull(d, hull);
  return d;
}

}  // namespace bubbledem::geometry
