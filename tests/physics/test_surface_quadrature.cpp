// The SEI quadrature's own accuracy: the default settings against a ten times finer
// refinement (refine_fraction 0.05, faces, edges and vertices subdivided rather than
// integrated by the radial rules), forces within 2.5 % of the surface forces' size and
// the lubrication radius within 3 %, on the cube with an edge, a vertex and a face towards the bubble and on an
// irregular fragment in a few orientations, at gaps through the film stage.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "bubbledem/config.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "physics/gap_query.hpp"
#include "physics/sei.hpp"
#include "physics/sei_fixtures.hpp"

using namespace bubbledem;

namespace {
using sei_test::R_b;
using sei_test::r_e;
using sei_test::table2_laws;

// The centre of mass above the bubble, lowered until the rounded hull's gap (Bullet's GJK on
// the hull with margin r_e) is h: the closest point need not lie straight above the centre.
Eigen::Vector3d centre_at_gap(const Shape& s, const Eigen::Matrix3d& R, double h) {
  double support = 0;
  for (const auto& v : s.vertices_m) support = std::max(support, -(R * v).z());
  auto collision = make_collision_shape(s, r_e);
  GapQuery query(*collision, R_b);
  Eigen::Quaterniond q(R);
  Eigen::Vector3d x(0, 0, R_b + h + r_e + support);
  for (int k = 0; k < 50; ++k) {
    Gap g = query(btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(x.x(), x.y(), x.z())));
    if (std::abs(g.h_m - h) < 1e-6 * h) break;
    x.z() -= (g.h_m - h) / std::max(g.n.z(), 0.5);
  }
  return x;
}

double relative_error(const Eigen::Vector3d& a, const Eigen::Vector3d& ref, double scale) {
  return (a - ref).norm() / scale;
}
}  // namespace

TEST_CASE("SEI quadrature: default refinement within 2.5 % of a ten times finer one", "[surface]") {
  struct Case {
    const char* shape;
    Eigen::Vector3d down;  // body direction pointed at the bubble
  };
  const Case cases[] = {{"cube", {1, 1, 1}},          {"cube", {1, 1, 0.2}},
                        {"cube", {0.05, 0.03, 1}},    {"irregular-e", {0.3, -0.5, 0.8}},
                        {"irregular-e", {-0.7, 0.2, -0.4}}, {"irregular-b", {0.1, 0.9, -0.2}}};
  SeiSettings fine;
  fine.refine_fraction = 0.05;
  fine.max_depth = 30;
  // An independent check of the radial rules for faces, edges and vertices:
  fine.faces = fine.edges = fine.vertices = SeiSettings::Rule::subdivide;
  for (const auto& c : cases) {
    Shape s = resolve_shape(c.shape, 100e-6);
    SurfaceGeometry g = make_surface_geometry(s, r_e);
    Eigen::Matrix3d R =
        Eigen::Quaterniond::FromTwoVectors(c.down.normalized(), Eigen::Vector3d(0, 0, -1))
            .toRotationMatrix();
    for (double h : {3e-9, 20e-9, 60e-9, 300e-9}) {
      Eigen::Vector3d x = centre_at_gap(s, R, h);
      SeiResult d = integrate_surface(g, table2_laws(), R, x, R_b);
      SeiResult f = integrate_surface(g, table2_laws(), R, x, R_b, fine);
      INFO(c.shape << " down " << c.down.transpose() << " h " << h << " evals " << d.evaluations
                   << " (fine " << f.evaluations << ")");
      // Each law's error against the size of all three (the double layer's net force nearly
      // cancels near its sign change, ~14 nm here).
      double scale = f.force[0].norm() + f.force[1].norm() + f.force[2].norm();
      for (int l = 0; l < 3; ++l) {
        INFO("law " << l << " default " << d.force[l].transpose() << " fine " << f.force[l].transpose());
        CHECK(relative_error(d.force[l], f.force[l], scale) < 0.025);
      }
      CHECK(d.lubrication_radius_m == Approx(f.lubrication_radius_m).epsilon(0.03));
    }
  }
}

namespace {
// The default settings against `other` at random orientations, directions from the bubble
// centre and gaps from 1 nm to 1 um: the largest difference of each law's force (against
// the size of all three) and of the lubrication radius.
struct Difference {
  double force = 0, radius = 0;
};
Difference worst_difference(const char* name, const SeiSettings& other, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N;
  std::uniform_real_distribution<double> U(0, 1);
  Shape s = resolve_shape(name, 100e-6);
  SurfaceGeometry g = make_surface_geometry(s, r_e);
  Difference worst;
  for (int k = 0; k < 40; ++k) {
    Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
    Eigen::Matrix3d R = q.normalized().toRotationMatrix();
    Eigen::Vector3d dir = Eigen::Vector3d(N(rng), N(rng), N(rng)).normalized();
    double h = std::pow(10, -9 + 3 * U(rng));
    Eigen::Vector3d x = dir * (R_b + 150e-6);
    for (int i = 0; i < 60; ++i) x -= dir * (rounded_hull_gap(g, R, x, R_b) - h);
    SeiResult a = integrate_surface(g, table2_laws(), R, x, R_b), b = integrate_surface(g, table2_laws(), R, x, R_b, other);
    double scale = b.force[0].norm() + b.force[1].norm() + b.force[2].norm();
    for (int l = 0; l < 3; ++l) worst.force = std::max(worst.force, relative_error(a.force[l], b.force[l], scale));
    worst.radius = std::max(worst.radius, std::abs(a.lubrication_radius_m / b.lubrication_radius_m - 1));
  }
  return worst;
}

// The cube and two fragments: the worst differences within the bounds.
void check_shapes(const SeiSettings& other, unsigned seed, double force_bound, double radius_bound) {
  for (const char* name : {"cube", "irregular-b", "irregular-e"}) {
    Difference d = worst_difference(name, other, seed);
    INFO(name << ": worst relative difference, forces " << d.force << ", R_eff " << d.radius);
    CHECK(d.force < force_bound);
    CHECK(d.radius < radius_bound);
  }
}
}  // namespace

TEST_CASE("SEI radial rules for faces, edges and vertices against fine subdivision at random poses",
          "[surface]") {
  // The exact rules (radial_rule.hpp) against subdividing faces, edges and vertices ten
  // times finer.
  SeiSettings fine;
  fine.faces = fine.edges = fine.vertices = SeiSettings::Rule::subdivide;
  fine.refine_fraction = 0.05;
  fine.max_depth = 30;
  check_shapes(fine, 3, 0.01, 0.01);
}

TEST_CASE("SEI force range: 25 gaps with the paraboloidal tail restored against 60 gaps",
          "[surface]") {
  // Beyond h0 + 25 h0 the 1/h^3 pressures carry 0.15 % of a paraboloidal gap's force, which
  // the restored tail gives back exactly; but an edge sloping away from a vertex adds a tail
  // ~ (h0/h)^(3/2), so this is the range's own error: within 1 % of the forces and 1.5 % of
  // R_eff (0.8 % and 1.4 % seen; a range of 20 gaps gave 1.3 % and 2.1 %).
  SeiSettings wide;
  wide.range_gaps = 60;
  check_shapes(wide, 5, 0.01, 0.015);
}
