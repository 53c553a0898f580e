// Shape construction: the analytic sphere, and a mesh's convex hull in its principal frame.
#include "bubbledem/shape.hpp"

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/convex_hull.hpp"
#include "bubbledem/geometry/mass_properties.hpp"
#include "bubbledem/geometry/principal_hull.hpp"
#include "bubbledem/geometry/shape_library.hpp"

namespace bubbledem {
namespace {

void check_diameter(double d) {
  if (!(d > 0) || !std::isfinite(d))
    throw InputError(fmt::format("particle diameter must be positive and finite, got {} m", d));
}

double max_radius(const std::vector<Eigen::Vector3d>& vertices) {
  double r = 0;
  for (const auto& v : vertices) r = std::max(r, v.norm());
  return r;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

double Shape::sphericity() const { return geometry::sphericity(volume_m3, area_m2); }

Shape make_sphere(double diameter_m) {
  check_diameter(diameter_m);
  const double r = diameter_m / 2;
  Shape s;
  s.name = "sphere";
  s.is_sphere = true;
  s.equivalent_radius_m = r;
  s.volume_m3 = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  s.area_m2 = 4 * std::numbers::pi * r * r;
  s.circumscribed_radius_m = r;
  s.inertia_per_mass_m2 = Eigen::Vector3d::Constant(0.4 * r * r);  // solid sphere: 2/5 m R^2
  return s;
}

Shape load_mesh_shape(const std::string& path, double diameter_m) {
  check_diameter(diameter_m);
  const geometry::TriangleMesh mesh = geometry::load_triangle_mesh(path);
  geometry::TriangleMesh hull = geometry::to_principal_frame(geometry::convex_hull(mesh.vertices, path));
  geometry::scale_mesh(hull, geometry::scale_to_diameter(geometry::mass_properties(hull).volume,
                                                         diameter_m));
  const geometry::MassProperties mp = geometry::mass_properties(hull);
  Shape s;
  s.name = std::filesystem::path(path).stem().string();
  s.source = path;
  s.equivalent_radius_m = diameter_m / 2;
  s.volume_m3 = mp.volume;
  s.area_m2 = geometry::surface_area(hull);
  s.circumscribed_radius_m = max_radius(hull.vertices);
  s.inertia_per_mass_m2 = mp.inertia.diagonal() / mp.volume;
  s.vertices_m = std::move(hull.vertices);
  s.triangles = std::move(hull.triangles);
  return s;
}

Shape resolve_shape(const std::string& name_or_path, double diameter_m) {
  if (name_or_path == "sphere") return make_sphere(diameter_m);
  const std::string shipped = geometry::shipped_shape_path(name_or_path);
  if (!shipped.empty()) return load_mesh_shape(shipped, diameter_m);
  std::error_code ec;  // a path that cannot even be looked up (too long) is the loader's to report
  if (std::filesystem::exists(name_or_path, ec) || (ec && ec != std::errc::no_such_file_or_directory))
    return load_mesh_shape(name_or_path, diameter_m);
  throw InputError("unknown shape '" + name_or_path +
                   "': not \"sphere\", a shipped mesh (" + join(geometry::shipped_shape_names()) +
                   ") or an existing mesh file");
}

}  // namespace bubbledem
