// Exact polyhedral mass properties against closed forms.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "geometry/mass_properties.hpp"
#include "geometry/principal_frame.hpp"
#include "geometry/principal_hull.hpp"
#include "geometry/solids.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using Eigen::Vector3d;
namespace geo = bubbledem::geometry;

TEST_CASE("unit cube: volume 1, centroid, inertia 1/6 per unit density", "[geometry][mass]") {
  auto m = solids::hull(solids::box_points(1, 1, 1));
  for (auto& v : m.vertices) v += Vector3d(3, -2, 7);
  const auto mp = geo::mass_properties(m);
  CHECK_THAT(mp.volume, WithinRel(1.0, 1e-12));
  CHECK((mp.centroid - Vector3d(3, -2, 7)).norm() < 1e-12);
  // Cube of side a: I = m a^2 / 6 about every centroidal axis, no products of inertia.
  CHECK((mp.inertia - Eigen::Matrix3d::Identity() / 6).norm() < 1e-12);
  CHECK_THAT(geo::surface_area(m), WithinRel(6.0, 1e-12));
}

TEST_CASE("regular tetrahedron: volume a^3/(6 sqrt 2), inertia m a^2/20", "[geometry][mass]") {
  const auto m = solids::hull(solids::tetrahedron_points());
  const double a = 2 * std::sqrt(2.0);
  const double v = a * a * a / (6 * std::sqrt(2.0));
  const auto mp = geo::mass_properties(m);
  CHECK_THAT(mp.volume, WithinRel(v, 1e-12));
  CHECK(mp.centroid.norm() < 1e-12);
  CHECK((mp.inertia - Eigen::Matrix3d::Identity() * v * a * a / 20).norm() < 1e-12 * v * a * a);
  CHECK_THAT(geo::surface_area(m), WithinRel(std::sqrt(3.0) * a * a, 1e-12));
}

TEST_CASE("rotated 1x2x3 box: principal moments m(b^2+c^2)/12 and axes recovered",
          "[geometry][mass]") {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  auto pts = solids::box_points(1, 2, 3);
  for (auto& p : pts) p = r * p + Vector3d(5, -3, 2);
  const auto mesh = solids::hull(pts);
  const auto mp = geo::mass_properties(mesh);
  CHECK_THAT(mp.volume, WithinRel(6.0, 1e-12));
  CHECK((mp.centroid - Vector3d(5, -3, 2)).norm() < 1e-12);
  std::vector<Vector3d> about;
  for (const auto& p : mesh.vertices) about.push_back(p - mp.centroid);
  const auto frame = geo::principal_frame(mp.inertia, about);
  // m = 6: about the 3-long axis 6(1+4)/12 = 2.5, the 2-long 6(1+9)/12 = 5, the 1-long 6.5.
  CHECK_THAT(frame.moments[0], WithinRel(2.5, 1e-12));
  CHECK_THAT(frame.moments[1], WithinRel(5.0, 1e-12));
  CHECK_THAT(frame.moments[2], WithinRel(6.5, 1e-12));
  CHECK_THAT(std::abs(frame.axes.col(0).dot(r.col(2))), WithinAbs(1.0, 1e-12));
  CHECK_THAT(std::abs(frame.axes.col(1).dot(r.col(1))), WithinAbs(1.0, 1e-12));
  CHECK_THAT(std::abs(frame.axes.col(2).dot(r.col(0))), WithinAbs(1.0, 1e-12));
  CHECK_THAT(frame.axes.determinant(), WithinAbs(1.0, 1e-12));
}

TEST_CASE("principal frame of the rotated box: diagonal inertia, COM at origin",
          "[geometry][mass]") {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(-1.1, Vector3d(0.3, -1, 0.2).normalized()).toRotationMatrix();
  auto pts = solids::box_points(1, 2, 3);
  for (auto& p : pts) p = r * p + Vector3d(0.1, 0.2, 0.3);
  const auto mp = geo::mass_properties(geo::to_principal_frame(solids::hull(pts)));
  CHECK(mp.centroid.norm() < 1e-12);
  Eigen::Matrix3d expected = Eigen::Vector3d(2.5, 5.0, 6.5).asDiagonal();
  CHECK((mp.inertia - expected).norm() < 1e-11);
}

TEST_CASE("closed-form sphericities of the Platonic solids", "[geometry][mass]") {
  auto psi = [](const std::vector<Vector3d>& p) {
    const auto m = solids::hull(p);
    return geo::sphericity(geo::mass_properties(m).volume, geo::surface_area(m));
  };
  // Psi = pi^(1/3) (6V)^(2/3) / A; exact values from V and A of each solid.
  const double pi13 = std::cbrt(std::numbers::pi);
  CHECK_THAT(psi(solids::box_points(1, 1, 1)), WithinRel(pi13 * std::pow(6.0, 2.0 / 3.0) / 6, 1e-12));
  CHECK_THAT(psi(solids::box_points(1, 1, 1)), WithinAbs(0.806, 5e-4));
  CHECK_THAT(psi(solids::tetrahedron_points()), WithinAbs(0.671, 5e-4));
  CHECK_THAT(psi(solids::octahedron_points()), WithinAbs(0.846, 5e-4));
  CHECK_THAT(psi(solids::icosahedron_points()), WithinAbs(0.939, 5e-4));
  // Octahedron |x|+|y|+|z| <= 1: V = 4/3, A = 4 sqrt 3.
  const auto oct = solids::hull(solids::octahedron_points());
  CHECK_THAT(geo::mass_properties(oct).volume, WithinRel(4.0 / 3.0, 1e-12));
  CHECK_THAT(geo::surface_area(oct), WithinRel(4 * std::sqrt(3.0), 1e-12));
  // Icosahedron of edge 2: V = (5/12)(3 + sqrt 5) 8, A = 5 sqrt 3 * 4.
  const auto ico = solids::hull(solids::icosahedron_points());
  CHECK_THAT(geo::mass_properties(ico).volume, WithinRel(5.0 / 12 * (3 + std::sqrt(5.0)) * 8, 1e-12));
  CHECK_THAT(geo::surface_area(ico), WithinRel(20 * std::sqrt(3.0), 1e-12));
}

TEST_CASE("scaling to an equivalent diameter gives the sphere's volume", "[geometry][mass]") {
  auto m = solids::hull(solids::box_points(1, 2, 3));
  const double d = 1e-4;
  geo::scale_mesh(m, geo::scale_to_diameter(geo::mass_properties(m).volume, d));
  CHECK_THAT(geo::mass_properties(m).volume, WithinRel(std::numbers::pi * d * d * d / 6, 1e-12));
  CHECK_THAT(geo::equivalent_diameter(geo::mass_properties(m).volume), WithinRel(d, 1e-12));
}
