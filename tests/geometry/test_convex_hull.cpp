// The double-precision hull: every input point inside, vertices exact, closed and outward.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <random>

#include "bubbledem/error.hpp"
#include "geometry/convex_hull.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/solids.hpp"

using Catch::Matchers::WithinRel;
using Eigen::Vector3d;
namespace geo = bubbledem::geometry;

namespace {

double max_height_above_hull(const geo::TriangleMesh& h, const std::vector<Vector3d>& pts) {
  double worst = -1e300;
  for (const auto& t : h.triangles) {
    const Vector3d n = (h.vertices[t[1]] - h.vertices[t[0]]).cross(h.vertices[t[2]] - h.vertices[t[0]]).normalized();
    for (const auto& p : pts) worst = std::max(worst, n.dot(p - h.vertices[t[0]]));
  }
  return worst;
}

std::vector<Vector3d> random_points(int n, bool on_sphere, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vector3d> p;
  for (int i = 0; i < n; ++i) {
    Vector3d x(g(rng), g(rng), g(rng));
    p.push_back(on_sphere ? Vector3d(x.normalized() * 2 + Vector3d(10, 0, 0)) : x);
  }
  return p;
}

}  // namespace

TEST_CASE("hull of random points contains them all and is closed", "[geometry][hull]") {
  const auto pts = random_points(3000, false, 7);
  const auto h = geo::convex_hull(pts, "random");
  CHECK(geo::is_closed(h));
  CHECK(max_height_above_hull(h, pts) < 1e-12);
  // Euler: a triangulated sphere has F = 2V - 4.
  CHECK(h.triangles.size() == 2 * h.vertices.size() - 4);
  for (const auto& v : h.vertices) CHECK(std::find(pts.begin(), pts.end(), v) != pts.end());
}

TEST_CASE("hull of points on a sphere keeps every point", "[geometry][hull]") {
  const auto pts = random_points(2000, true, 11);
  const auto h = geo::convex_hull(pts, "sphere points");
  CHECK(h.vertices.size() == pts.size());
  CHECK(geo::mass_properties(h).volume > 0);
  CHECK(max_height_above_hull(h, pts) < 1e-12);
}

TEST_CASE("hull of a cube with coplanar grid points is the cube", "[geometry][hull]") {
  std::vector<Vector3d> pts;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j)
      for (int k = 0; k <= 4; ++k) pts.emplace_back(i * 0.25, j * 0.25, k * 0.25);
  const auto h = geo::convex_hull(pts, "grid");
  CHECK(h.vertices.size() == 8);
  CHECK_THAT(geo::mass_properties(h).volume, WithinRel(1.0, 1e-12));
  CHECK_THAT(geo::surface_area(h), WithinRel(6.0, 1e-12));
}

TEST_CASE("hull of coplanar or too few points is an InputError", "[geometry][hull]") {
  CHECK_THROWS_AS(geo::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "three"), bubbledem::InputError);
  CHECK_THROWS_AS(geo::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}}, "flat"),
                  bubbledem::InputError);
  CHECK_THROWS_AS(geo::convex_hull({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}, "line"),
                  bubbledem::InputError);
}
