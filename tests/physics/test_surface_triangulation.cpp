// How much the surface model depends on how a hull's flat faces are cut into triangles: the
// cube with each square face split along its other diagonal, at poses face, edge and vertex
// down, level and tilted, 1 um to 20 nm. The surface forces and their torque are the same to
// round-off face or vertex down and level, else within 1e-4 of the laws' magnitudes (measured
// 1.5e-5, a face tilted by 0.03 rad; torque within 1e-3 of them times the half side, measured
// 1.7e-4 edge down at 1 um); the squeeze film's R_eff, from per-triangle
// quadrature of the film nodes, within 1 % (measured: 0 face or edge down level, 1.4e-3
// vertex down, 7.5e-3 a face tilted by 0.03 rad). Issue 15: Qhull cut
// the cube's faces along the other diagonals and a face-down cube test failed by 34 %; the
// cause was not this (docs/shapes.md, "The convex hull: Quickhull today, Qhull next").
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <map>

#include "physics/sei.hpp"
#include "physics/sei_fixtures.hpp"

using namespace bubbledem;

namespace {

Eigen::Vector3d normal_of(const Shape& s, const std::array<int, 3>& t) {
  const auto &a = s.vertices_m[t[0]], &b = s.vertices_m[t[1]], &c = s.vertices_m[t[2]];
  return (b - a).cross(c - a).normalized();
}

// Each pair of coplanar triangles (u s1 s2) and (w s2 s1) sharing the diagonal s1 s2 becomes
// (u s1 w) and (u w s2): the quad u s1 w s2 split along u w instead.
Shape flip_diagonals(const Shape& s) {
  Shape out = s;
  out.triangles.clear();
  std::vector<bool> done(s.triangles.size(), false);
  for (size_t i = 0; i < s.triangles.size(); ++i) {
    if (done[i]) continue;
    for (size_t j = i + 1; j < s.triangles.size() && !done[i]; ++j) {
      if (done[j] || (normal_of(s, s.triangles[i]) - normal_of(s, s.triangles[j])).norm() > 1e-12) continue;
      const auto &t1 = s.triangles[i], &t2 = s.triangles[j];
      for (int k = 0; k < 3 && !done[i]; ++k) {
        int u = t1[k], s1 = t1[(k + 1) % 3], s2 = t1[(k + 2) % 3];
        for (int m = 0; m < 3; ++m)
          if (t2[(m + 1) % 3] == s2 && t2[(m + 2) % 3] == s1) {
            int w = t2[m];
            out.triangles.push_back({u, s1, w});
            out.triangles.push_back({u, w, s2});
            done[i] = done[j] = true;
            break;
          }
      }
    }
    REQUIRE(done[i]);  // every cube triangle has its coplanar partner
  }
  return out;
}

// The centre of mass above the bubble's top with the rounded hull at gap h (its exact gap,
// rounded_hull_gap, a few Newton steps from the vertices' support).
Eigen::Vector3d centre_at_gap(const SurfaceGeometry& g, const Shape& s, const Eigen::Quaterniond& q, double h) {
  double support = 0;
  for (const auto& v : s.vertices_m) support = std::max(support, -(q * v).z());
  Eigen::Vector3d x(0, 0, sei_test::R_b + h + sei_test::r_e + support);
  for (int i = 0; i < 4; ++i) x.z() += h - rounded_hull_gap(g, q.toRotationMatrix(), x, sei_test::R_b);
  return x;
}

}  // namespace

TEST_CASE("the surface model of a cube does not depend on its faces' diagonals", "[surface]") {
  Shape cube = resolve_shape("cube", 100e-6);
  Shape flipped = flip_diagonals(cube);
  REQUIRE(flipped.triangles.size() == cube.triangles.size());
  REQUIRE(flipped.triangles != cube.triangles);
  SurfaceGeometry g = make_surface_geometry(cube, sei_test::r_e),
                  f = make_surface_geometry(flipped, sei_test::r_e);
  CHECK(f.edges.size() == g.edges.size());  // no spurious edge along a diagonal
  CHECK(g.edges.size() == 12);
  const Eigen::Vector3d face = sei_test::a_face_normal(cube), vertex = sei_test::a_vertex(cube);
  Eigen::Vector3d edge;  // the middle of triangles[0]'s shortest side: a cube edge
  double shortest = 1e300;
  for (int k = 0; k < 3; ++k) {
    const auto &a = cube.vertices_m[cube.triangles[0][k]], &b = cube.vertices_m[cube.triangles[0][(k + 1) % 3]];
    if ((b - a).norm() < shortest) shortest = (b - a).norm(), edge = 0.5 * (a + b);
  }
  SeiSettings settings;
  settings.film_range_m = 100e-6;
  for (const Eigen::Vector3d& down : {face, edge, vertex})
    for (double tilt : {0.0, 1e-4, 0.03})
      for (double h : {1e-6, 0.2e-6, 20e-9}) {
        CAPTURE(down.transpose(), tilt, h);
        Eigen::Quaterniond q = Eigen::AngleAxisd(tilt, Eigen::Vector3d(1, 2, 0).normalized()) *
                               sei_test::pointing_down(down);
        Eigen::Vector3d x = centre_at_gap(g, cube, q, h);
        REQUIRE(rounded_hull_gap(f, q.toRotationMatrix(), x, sei_test::R_b) == Catch::Detail::Approx(h).epsilon(1e-9));
        SeiResult a = integrate_surface(g, sei_test::table2_laws(), q.toRotationMatrix(), x, sei_test::R_b, settings);
        SeiResult b = integrate_surface(f, sei_test::table2_laws(), q.toRotationMatrix(), x, sei_test::R_b, settings);
        Eigen::Vector3d Fa = a.force[0] + a.force[1] + a.force[2], Fb = b.force[0] + b.force[1] + b.force[2];
        // Against the laws' magnitudes (their sum nearly cancels where attraction meets repulsion);
        // the torque about the centre of mass against that times the half side's lever.
        const double scale = a.force[0].norm() + a.force[1].norm() + a.force[2].norm();
        CHECK((Fa - Fb).norm() <= 1e-4 * scale);
        CHECK((a.torque - b.torque).norm() <= 1e-3 * scale * 40e-6);
        CHECK(b.lubrication_radius_m == Catch::Detail::Approx(a.lubrication_radius_m).epsilon(0.01));
        CHECK(b.h0_m == Catch::Detail::Approx(a.h0_m).epsilon(1e-12));
      }
}
