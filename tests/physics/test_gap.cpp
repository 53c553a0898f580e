// Bullet's GJK gap against exact geometry, 0.5 nm to 1 mm (docs/model.md section 2), and the
// certified gap (GJK checked, exact where it stopped early) against brute force.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>
#include <numbers>

#include "bubbledem/geometry/closest_point.hpp"
#include "physics/gap_query.hpp"
#include "bubbledem/shape.hpp"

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
  s.equivalent_radius_m = std::cbrt(6 * half.prod() / std::numbers::pi);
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

namespace {
// The exact gap by brute force, independent of the hull's triangulation: the closest point of a
// polytope lies on a triangle of its vertices, and every such triangle lies inside it, so
// the least distance over all vertex triples is the distance. Minus the margin and R_b.
double brute_force_gap(const Shape& s, const Eigen::Quaterniond& q, const Eigen::Vector3d& x,
                       double margin) {
  std::vector<Eigen::Vector3d> V;
  for (const auto& v : s.vertices_m) V.push_back(x + q * v);
  double best = 1e300;
  for (size_t i = 0; i < V.size(); ++i)
    for (size_t j = i + 1; j < V.size(); ++j)
      for (size_t k = j + 1; k < V.size(); ++k)
        best = std::min(best, geometry::closest_on_triangle(Eigen::Vector3d::Zero(), V[i], V[j], V[k]).norm());
  return best - margin - R_b;
}
}  // namespace

TEST_CASE("certified polyhedron gap: exact where Bullet's GJK stops early", "[gap]") {
  Shape c = resolve_shape("irregular-c", 100e-6);
  // A pose found by scanning random poses: GJK reports 125 nm, the gap is 16 nm.
  Eigen::Quaterniond q(-0.28811551428077764, -0.56968727463847024, -0.7686523270686787,
                       -0.040242510329505918);
  Eigen::Vector3d x(-6.5292738123598075e-05, 0.00045202104926110088, -0.00034342045123555141);
  for (double margin : {0.0, 2e-6}) {
    auto hull = make_collision_shape(c, margin);
    GapQuery gjk_alone(*hull, R_b), certified(*hull, R_b, c, margin);
    double exact = brute_force_gap(c, q, x, margin);
    Gap raw = gjk_alone(pose(q, x)), g = certified(pose(q, x));
    INFO("margin " << margin << ": exact " << exact << ", GJK alone " << raw.h_m);
    CHECK(exact + margin == Approx(15.9744e-9).epsilon(1e-4));
    CHECK(raw.h_m - exact > 50e-9);  // documents the failure (a newer Bullet may fix it)
    CHECK(std::abs(g.h_m - exact) < 1e-13);
    CHECK(std::abs(g.c.norm() - (R_b + exact)) < 1e-12);  // the point is on the gap's far end
    CHECK(g.n.dot(g.c.normalized()) == Approx(1).epsilon(1e-12));
    CHECK(certified.exact_fallbacks() == 1);
  }
}

TEST_CASE("certified polyhedron gap against brute force at random poses, every shipped shape",
          "[gap]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> N;
  std::uniform_real_distribution<double> U(0, 1);
  for (const char* name : {"cube", "irregular-a", "irregular-b", "irregular-c", "irregular-d",
                           "irregular-e", "irregular-f"}) {
    Shape s = resolve_shape(name, 100e-6);
    auto hull = make_collision_shape(s, 2e-6);
    GapQuery query(*hull, R_b, s, 2e-6);
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
      Eigen::Quaterniond q(N(rng), N(rng), N(rng), N(rng));
      q.normalize();
      Eigen::Vector3d dir(N(rng), N(rng), N(rng));
      dir.normalize();
      // A centre distance giving gaps from about -1 um to 3 um.
      Eigen::Vector3d x = dir * (R_b + 2e-6);
      x += dir * (50e-6 - (brute_force_gap(s, q, x, 2e-6) + 2e-6)) + dir * (4e-6 * U(rng) - 1e-6);
      double exact = brute_force_gap(s, q, x, 2e-6);
      worst = std::max(worst, std::abs(query(pose(q, x)).h_m - exact));
    }
    INFO(name << ": worst |certified - exact| " << worst << " m, GJK uncertified in "
              << query.exact_fallbacks() << " of 300");
    CHECK(worst < 1e-11);
  }
}
