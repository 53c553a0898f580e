// The double-precision hull on near-degenerate input: points jittered 1e-13 off the faces,
// repeated, nearly coplanar (a scan's cloud; a UV sphere's quads): closed, Euler's F = 2V - 4,
// vertices among the inputs, no point above a triangle by 1e-12 of the size, exact volume and
// area. The scan-like cloud is why the hull is Qhull's (docs/shapes.md, "The convex hull:
// Qhull"): the former own Quickhull folded on seeds 3-9 of it.
#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <unistd.h>

#include "bubbledem/error.hpp"
#include "geometry/convex_hull.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/solids.hpp"

using Catch::Matchers::WithinRel;
using Eigen::Vector3d;
namespace geo = bubbledem::geometry;

namespace {

// Height of each point above the triangles it projects into. Slivers (altitude below 1e-6 of
// `size`) are skipped: their corners' rounding over so small an altitude leaves their plane
// undefined (their area is checked through the total). A nearly degenerate hull has thin
// triangles whose extended planes tilt by (corner error / altitude), so the extended-plane
// test above does not apply to it.
double max_local_height(const geo::TriangleMesh& h, const std::vector<Vector3d>& pts, double size) {
  double worst = -1e300;
  for (const auto& t : h.triangles) {
    const Vector3d &a = h.vertices[t[0]], &b = h.vertices[t[1]], &c = h.vertices[t[2]];
    const Vector3d n = (b - a).cross(c - a);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    if (n.norm() / longest < 1e-6 * size) continue;
    for (const auto& p : pts) {
      const Vector3d w = p - a;
      const double u = w.cross(c - a).dot(n) / n.squaredNorm(), v = (b - a).cross(w).dot(n) / n.squaredNorm();
      if (u >= 0 && v >= 0 && u + v <= 1) worst = std::max(worst, n.normalized().dot(w));
    }
  }
  return worst;
}

// A scan-like cloud on an icosahedron of edge 100 centred at (1000, -500, 250): on each face
// 300 random points and 20 points along each edge, each point once exactly and up to twice
// more jittered by up to 1e-13 of the size per coordinate (duplicates and nearly coplanar
// points everywhere), and interior points.
std::vector<Vector3d> scan_like_points(const geo::TriangleMesh& ico, double size, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), jit(-1, 1);
  const Vector3d offset(1000, -500, 250);
  std::vector<Vector3d> p;
  auto emit = [&](const Vector3d& x) {
    p.push_back(x);
    for (int copies = int(3 * u(rng)); copies > 0; --copies) {
      const double dx = jit(rng), dy = jit(rng), dz = jit(rng);
      p.push_back(x + 1e-13 * size * Vector3d(dx, dy, dz));
    }
  };
  for (const auto& t : ico.triangles) {
    const Vector3d a = 50 * ico.vertices[t[0]] + offset, b = 50 * ico.vertices[t[1]] + offset,
                   c = 50 * ico.vertices[t[2]] + offset;
    for (int i = 0; i < 300; ++i) {
      double s = u(rng), r = u(rng);
      if (s + r > 1) s = 1 - s, r = 1 - r;
      emit(a + s * (b - a) + r * (c - a));
    }
    for (int i = 0; i < 20; ++i)
      for (const auto& [from, to] : {std::pair(a, b), std::pair(b, c), std::pair(c, a)})
        emit(from + (to - from) * (i / 20.0));
  }
  for (int i = 0; i < 2000; ++i) {
    const double dx = jit(rng), dy = jit(rng), dz = jit(rng);
    emit(offset + 40 * Vector3d(dx, dy, dz));
  }
  return p;
}

// The vertices of a UV sphere with nu x (nv - 1) + 2 points: every point on the hull, and
// each quad between two rings exactly planar in theory (four coplanar points).
std::vector<Vector3d> uv_sphere_points(int nu, int nv) {
  std::vector<Vector3d> p = {{0, 0, 1}, {0, 0, -1}};
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = std::numbers::pi * j / nv, ph = 2 * std::numbers::pi * i / nu;
      p.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  return p;
}

}  // namespace

// The messages name the file and say what is wrong.
TEST_CASE("hull's InputErrors name the source and the reason", "[geometry][hull]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(geo::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, "square.stl"),
                    Contains("square.stl") && Contains("flat or degenerate"));
  CHECK_THROWS_WITH(geo::convex_hull(std::vector<Vector3d>(5, Vector3d(1, 2, 3)), "dot.stl"),
                    Contains("dot.stl") && Contains("flat or degenerate"));
  CHECK_THROWS_WITH(geo::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::nan("")}}, "nan.ply"),
                    Contains("nan.ply") && Contains("non-finite"));
}

// The hull writes nothing to stderr, errors included (fd 2 is redirected to a file here while
// flat, collinear and nearly coplanar inputs are hulled): a library must not print.
TEST_CASE("hull writes nothing to stderr", "[geometry][hull]") {
  std::fflush(stderr);
  FILE* capture = std::tmpfile();
  REQUIRE(capture);
  const int saved = dup(2);
  dup2(fileno(capture), 2);
  for (const auto& pts : std::vector<std::vector<Vector3d>>{
           {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}},
           {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1e-300}}})
    CHECK_THROWS_AS(geo::convex_hull(pts, "flat"), bubbledem::InputError);
  const auto ico = geo::convex_hull(solids::icosahedron_points(), "icosahedron");
  CHECK(geo::is_closed(geo::convex_hull(scan_like_points(ico, 100, 4), "scan")));
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  CHECK(std::ftell(capture) == 0);
  std::fclose(capture);
}

// The UV sphere's quads are planar in theory, not after rounding: each is split either way
// or kept as two triangles at a hair's angle; the hull's volume and area are the polyhedron's,
// built here from the same points.
TEST_CASE("hull of a UV sphere is the UV polyhedron", "[geometry][hull]") {
  const int nu = 60, nv = 30;
  const auto pts = uv_sphere_points(nu, nv);
  geo::TriangleMesh uv{pts, {}, {}};
  auto ring = [&](int j, int i) { return j == 0 ? 0 : j == nv ? 1 : 2 + (j - 1) * nu + i % nu; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      if (j > 0) uv.triangles.push_back({ring(j, i), ring(j + 1, i), ring(j, i + 1)});
      if (j + 1 < nv) uv.triangles.push_back({ring(j, i + 1), ring(j + 1, i), ring(j + 1, i + 1)});
    }
  REQUIRE(geo::is_closed(uv));
  const auto h = geo::convex_hull(pts, "uv sphere");
  CHECK(geo::is_closed(h));
  CHECK(h.triangles.size() == 2 * h.vertices.size() - 4);
  for (const auto& v : h.vertices) CHECK(std::find(pts.begin(), pts.end(), v) != pts.end());
  CHECK(max_local_height(h, pts, 2) < 1e-12 * 2);
  CHECK_THAT(geo::mass_properties(h).volume, WithinRel(std::abs(geo::mass_properties(uv).volume), 1e-12));
  CHECK_THAT(geo::surface_area(h), WithinRel(geo::surface_area(uv), 1e-12));
}

// A unit cube with 400 random points on each face, each moved off it by up to 1e-13 (in or
// out) and some repeated exactly: a hull of slightly bumpy faces, every point inside it.
TEST_CASE("hull of a cube with points jittered 1e-13 off its faces", "[geometry][hull]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1), jit(-1e-13, 1e-13);
  std::vector<Vector3d> pts = solids::box_points(1, 1, 1);
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-0.5, 0.5})
      for (int k = 0; k < 400; ++k) {
        Vector3d x(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
        x[axis] = side + jit(rng);
        pts.push_back(x);
        if (k % 10 == 0) pts.push_back(x);
      }
  const auto h = geo::convex_hull(pts, "jittered cube");
  CHECK(geo::is_closed(h));
  CHECK(h.triangles.size() == 2 * h.vertices.size() - 4);
  for (const auto& v : h.vertices) CHECK(std::find(pts.begin(), pts.end(), v) != pts.end());
  CHECK(max_local_height(h, pts, 1) < 1e-12);
  CHECK_THAT(geo::mass_properties(h).volume, WithinRel(1.0, 1e-12));
  CHECK_THAT(geo::surface_area(h), WithinRel(6.0, 1e-12));
}

// A scan's cloud: nearly coplanar, repeated, jittered points on an icosahedron's faces and
// edges. Tolerance 1e-12 of the size, ten times the jitter: a point may sit a jitter above the
// ideal face, and Qhull merges facets non-convex within its round-off (about 1e-15 of the
// coordinates, 1e-14 of the size). Volume and area: the exact icosahedron's within 1e-11 (the
// jitter moves the faces by ~1e-13 of the size). A triangulation folded over a merged facet
// keeps the volume but overcounts the area: the former own Quickhull did, by 2.3-32 % on seeds
// 3-9, as does Qhull's own 'Qt' (1.6e-4 on one seed).
TEST_CASE("hull of a scan-like cloud with nearly coplanar duplicated points", "[geometry][hull]") {
  const auto ico = geo::convex_hull(solids::icosahedron_points(), "icosahedron");
  const double edge = 100, size = edge * std::sqrt(1 + std::pow((1 + std::sqrt(5.0)) / 2, 2));
  for (unsigned seed = 1; seed <= 10; ++seed) {
    INFO("seed " << seed);
    const auto pts = scan_like_points(ico, size, seed);
    const auto h = geo::convex_hull(pts, "scan");
    CHECK(geo::is_closed(h));
    CHECK(h.triangles.size() == 2 * h.vertices.size() - 4);
    for (const auto& v : h.vertices) CHECK(std::find(pts.begin(), pts.end(), v) != pts.end());
    CHECK_THAT(geo::mass_properties(h).volume, WithinRel(5 * (3 + std::sqrt(5.0)) / 12 * std::pow(edge, 3), 1e-11));
    CHECK_THAT(geo::surface_area(h), WithinRel(5 * std::sqrt(3.0) * edge * edge, 1e-11));
    CHECK(max_local_height(h, pts, size) < 1e-12 * size);
  }
}
