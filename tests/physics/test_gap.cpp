// Bullet's GJK gap against exact geometry, 0.5 nm to 1 mm (MODEL.md section 2).
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "bubbledem/physics/gap.hpp"

using namespace bubbledem;

namespace {
constexpr double R_b = 500e-6;
const double kGaps[] = {0.5e-9, 1e-9, 10e-9, 61.5e-9, 1e-6, 10e-6, 100e-6, 1e-3};

btTransform pose(const Eigen::Quaterniond& q, const Eigen::Vector3d& x) {
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(x.x(), x.y(), x.z()));
}

Shape box_shape(const Eigen::Vector3d& half) {
  Shape s;
  s.name = "box";
  for (int i = 0; i < 8; ++i)
    s.vertices_m.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                              (i & 4 ? 1 : -1) * half.z());
  s.equivalent_radius_m = std::cbrt(6 * half.prod() / 3.14159265358979323846);
  return s;
}

// Exact distance from the bubble centre (world origin) to a box at pose (q, x).
double box_distance_to_origin(const Eigen::Vector3d& half, const Eigen::Quaterniond& q,
                              const Eigen::Vector3d& x) {
  Eigen::Vector3d o = q.conjugate() * (-x);  // the origin in the box frame
  return (o.cwiseAbs() - half).cwiseMax(0.0).norm();
}
}  // namespace

TEST_CASE("sphere gap: h = |x| - R_b - R to 0.01 nm", "[gap]") {
  Shape sphere = make_sphere(100e-6);
  auto shape = make_collision_shape(sphere);
  GapQuery query(*shape, R_b);
  Eigen::Vector3d dir = Eigen::Vector3d(0.3, -0.2, 0.9).normalized();
  for (double h : kGaps) {
    Eigen::Vector3d x = (R_b + 50e-6 + h) * dir;
    Gap g = query(pose(Eigen::Quaterniond::Identity(), x));
    INFO("h = " << h);
    CHECK(std::abs(g.h_m - h) < 1e-11);
    CHECK((g.n - dir).norm() < 1e-9);
    CHECK((g.c - (R_b + h) * dir).norm() < 1e-10);
  }
  // Overlap: h = -5 um.
  Gap g = query(pose(Eigen::Quaterniond::Identity(), (R_b + 45e-6) * dir));
  CHECK(std::abs(g.h_m + 5e-6) < 1e-11);
}

TEST_CASE("polyhedron gap: face, edge and vertex approaches to 0.01 nm", "[gap]") {
  Eigen::Vector3d half(20e-6, 30e-6, 40e-6);
  Shape box = box_shape(half);
  auto shape = make_collision_shape(box);
  GapQuery query(*shape, R_b);
  const Eigen::Quaterniond orientations[] = {
      Eigen::Quaterniond::Identity(),
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Quaterniond(Eigen::AngleAxisd(2.1, Eigen::Vector3d(-1, 0.5, 0.2).normalized()))};
  for (const auto& q : orientations) {
    for (double h : kGaps) {
      // Place the box so that its support point towards the bubble is at distance R_b + h.
      Eigen::Vector3d dir = Eigen::Vector3d(0.2, 0.1, 1).normalized();
      Eigen::Vector3d x = (R_b + h + 60e-6) * dir;
      double exact = box_distance_to_origin(half, q, x) - R_b;
      Gap g = query(pose(q, x));
      INFO("h = " << h << ", exact = " << exact);
      CHECK(std::abs(g.h_m - exact) < 1e-11);
      CHECK(std::abs(g.c.norm() - (R_b + exact)) < 1e-11);
    }
  }
}

TEST_CASE("polyhedron gap when overlapping the bubble (attached particles)", "[gap]") {
  Eigen::Vector3d half(20e-6, 30e-6, 40e-6);
  Shape box = box_shape(half);
  auto shape = make_collision_shape(box);
  GapQuery query(*shape, R_b);
  Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
  for (double depth : {1e-9, 1e-6, 20e-6}) {
    Eigen::Vector3d x(0, 0, R_b + 30e-6 - depth);
    double exact = box_distance_to_origin(half, q, x) - R_b;
    Gap g = query(pose(q, x));
    INFO("depth = " << depth << ", exact = " << exact);
    CHECK(exact < 0);
    CHECK(std::abs(g.h_m - exact) < 1e-11);
  }
}
