// The particle-particle gap (physics/pair_gap.hpp) against closed forms: two spheres; cubes
// face to face, edge to face and vertex to face; a polyhedron at random poses over a much
// larger cube's face (the gap is then the polyhedron's lowest vertex above that face);
// overlapping cubes (the overlap along the axis); a sphere against a cube (the distance from
// the centre to the box). Every configuration is also turned by a random global rotation.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "bubbledem/geometry/closest_point.hpp"
#include "physics/gap_query.hpp"
#include "bubbledem/physics/pair_gap.hpp"
#include "bubbledem/shape.hpp"

using namespace bubbledem;

namespace {

constexpr double kTol_m = 1e-11;  // the query's certificate, 0.01 nm

btTransform pose(const Eigen::Quaterniond& q, const Eigen::Vector3d& x) {
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(x.x(), x.y(), x.z()));
}

Model model(const std::string& name, double diameter_m) {
  Params p;
  p.particle_diameter_m = diameter_m;
  // The pair's gap does not see the bubble; it is kept larger than the particle, as compile's
  // validate requires (a 2 mm cube meets no 1 mm bubble).
  p.bubble_radius_m = std::max(p.bubble_radius_m, 2 * diameter_m);
  return compile(p, resolve_shape(name, diameter_m));
}

// The side of the cube mesh's Model, its hull checked axis-aligned in the body frame (the
// principal frame of a cube is the mesh's own when the inertia is isotropic).
double cube_side(const Model& m) {
  double half = 0;
  for (const auto& v : m.shape->vertices_m) half = std::max(half, v.cwiseAbs().maxCoeff());
  for (const auto& v : m.shape->vertices_m)
    REQUIRE((v.cwiseAbs().array() - half).abs().maxCoeff() < 1e-15);
  return 2 * half;
}

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
}

// The query's answer for the pair (a at pose (qa, xa), b at (qb, xb)) turned about the origin
// by the global rotation G: h is unchanged, n and the points are turned back.
PairGeometry turned(PairGapQuery& query, const Model& a, Eigen::Quaterniond qa,
                    Eigen::Vector3d xa, const Model& b, Eigen::Quaterniond qb, Eigen::Vector3d xb,
                    const Eigen::Quaterniond& G) {
  PairGeometry g = query(a, pose(G * qa, G * xa), b, pose(G * qb, G * xb));
  g.n = G.conjugate() * g.n, g.c_a = G.conjugate() * g.c_a, g.c_b = G.conjugate() * g.c_b;
  return g;
}

void check_consistent(const PairGeometry& g) {
  CHECK(std::abs(g.n.norm() - 1) < 1e-12);
  if (g.h_m > 0) CHECK(std::abs((g.c_b - g.c_a).norm() - g.h_m) < kTol_m);
  if (g.h_m > 0) CHECK((g.c_b - g.c_a).dot(g.n) > 0);
}

}  // namespace

TEST_CASE("pair gap: two spheres, analytic", "[pair]") {
  Model a = model("sphere", 100e-6), b = model("sphere", 60e-6);
  PairGapQuery query;
  Eigen::Vector3d xa(1e-4, -2e-4, 3e-5), dir = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  for (double h : {-5e-6, -1e-9, 0.0, 1e-9, 61e-9, 1e-5}) {
    Eigen::Vector3d xb = xa + (80e-6 + h) * dir;
    PairGeometry g = query(a, pose(Eigen::Quaterniond::Identity(), xa), b,
                           pose(Eigen::Quaterniond(0.6, 0, 0.8, 0), xb));
    CHECK(std::abs(g.h_m - h) < 1e-18);
    CHECK((g.n - dir).norm() < 1e-12);
    CHECK((g.c_a - (xa + 50e-6 * dir)).norm() < 1e-17);
    CHECK((g.c_b - (xb - 30e-6 * dir)).norm() < 1e-17);
  }
}

TEST_CASE("pair gap: cubes face to face, edge to face, vertex to face", "[pair]") {
  Model a = model("cube", 100e-6), b = model("cube", 100e-6);
  const double s = cube_side(a);
  const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0);
  // b's orientation and the reach of its hull towards -x: s/2, s/sqrt(2) (turned 45 deg about
  // z: an edge along z faces a), s sqrt(3)/2 (a body diagonal along x: a vertex faces a).
  Eigen::Quaterniond face = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond edge(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()));
  Eigen::Quaterniond vertex =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(-1, 0, 0));
  const std::pair<Eigen::Quaterniond, double> cases[] = {
      {face, s / 2}, {edge, s / r2}, {vertex, s * r3 / 2}};
  std::mt19937_64 rng(7);
  PairGapQuery query;
  for (const auto& [qb, reach] : cases) {
    for (double h : {0.5e-9, 10e-9, 61.5e-9, 1e-6, 30e-6}) {
      Eigen::Quaterniond G = random_rotation(rng);
      Eigen::Vector3d xb(s / 2 + reach + h, 0.1 * s, -0.05 * s);
      if (reach != s / 2) xb.y() = xb.z() = 0;  // b's edge or vertex over a's face centre
      PairGeometry g = turned(query, a, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                              b, qb, xb, G);
      INFO("reach " << reach / s << " s, h = " << h << ": got " << g.h_m);
      CHECK(std::abs(g.h_m - h) < kTol_m);
      CHECK((g.n - Eigen::Vector3d::UnitX()).norm() < 1e-6);
      CHECK(std::abs(g.c_a.x() - s / 2) < kTol_m);
      check_consistent(g);
    }
  }
}

TEST_CASE("pair gap: polyhedra at random poses over a large cube's face", "[pair]") {
  Model plate = model("cube", 2e-3);
  const double half = cube_side(plate) / 2;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  long fallbacks = 0;
  for (const char* name : {"cube", "irregular-a", "irregular-c"}) {
    Model b = model(name, 100e-6);
    PairGapQuery query;
    for (int i = 0; i < 150; ++i) {
      Eigen::Quaterniond qb = random_rotation(rng), G = random_rotation(rng);
      double h = std::pow(10.0, -9.5 + 5 * (u(rng) + 1) / 2);  // 0.3 nm to 30 um
      // The gap is b's lowest vertex (along x) above a's face x = half: b's centre placed so.
      Eigen::Matrix3d R = qb.toRotationMatrix();
      double low = 0;
      for (const auto& v : b.shape->vertices_m) low = std::min(low, (R * v).x());
      Eigen::Vector3d xb(half + h - low, 200e-6 * u(rng), 200e-6 * u(rng));
      PairGeometry g = turned(query, plate, Eigen::Quaterniond::Identity(),
                              Eigen::Vector3d::Zero(), b, qb, xb, G);
      INFO(name << " pose " << i << ", h = " << h << ": got " << g.h_m);
      CHECK(std::abs(g.h_m - h) < kTol_m);
      CHECK(std::abs(g.n.x() - 1) < 1e-6);
      check_consistent(g);
      // b against a: the same gap, the opposite normal.
      PairGeometry r = turned(query, b, qb, xb, plate, Eigen::Quaterniond::Identity(),
                              Eigen::Vector3d::Zero(), G);
      CHECK(std::abs(r.h_m - g.h_m) < kTol_m);
      CHECK((r.n + g.n).norm() < 1e-6);
    }
    fallbacks += query.exact_fallbacks();
  }
  INFO("pair gap: " << fallbacks << " exact fallbacks in 900 polyhedron queries");
  CHECK(fallbacks < 45);  // GJK certified at least 95 % of the time (measured: 5 of 900)
}

TEST_CASE("pair gap: overlapping cubes, the overlap along the axis", "[pair]") {
  Model a = model("cube", 100e-6), b = model("cube", 100e-6);
  const double s = cube_side(a);
  std::mt19937_64 rng(3);
  PairGapQuery query;
  for (double depth : {1e-9, 1e-7, 1e-6, 5e-6}) {
    Eigen::Quaterniond G = random_rotation(rng);
    Eigen::Vector3d xb(s - depth, 0.2 * s, 0.1 * s);
    PairGeometry g = turned(query, a, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                            b, Eigen::Quaterniond::Identity(), xb, G);
    INFO("depth " << depth << ": h = " << g.h_m);
    CHECK(std::abs(g.h_m + depth) < 1e-9 * depth);
    CHECK((g.n - Eigen::Vector3d::UnitX()).norm() < 1e-9);
    PairGeometry r = turned(query, b, Eigen::Quaterniond::Identity(), xb, a,
                            Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), G);
    CHECK(std::abs(r.h_m + depth) < 1e-9 * depth);
    CHECK((r.n + Eigen::Vector3d::UnitX()).norm() < 1e-9);
  }
}

TEST_CASE("pair gap: a sphere against a cube, distance to the box minus R", "[pair]") {
  Model cube = model("cube", 100e-6), ball = model("sphere", 40e-6);
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(cube_side(cube) / 2);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  PairGapQuery query, swapped;
  for (int i = 0; i < 100; ++i) {
    Eigen::Quaterniond q = random_rotation(rng);
    Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    double h = std::pow(10.0, -9.5 + 5 * (u(rng) + 1) / 2);
    // Walk out from the cube's centre along dir (body frame) until the box distance is R + h.
    double lo = 0, hi = 1e-3;
    auto box = [&](double t) { return ((t * dir).cwiseAbs() - half).cwiseMax(0.0).norm(); };
    for (int k = 0; k < 200; ++k) (box(0.5 * (lo + hi)) < 20e-6 + h ? lo : hi) = 0.5 * (lo + hi);
    Eigen::Vector3d o = hi * dir, x = Eigen::Vector3d(1e-4, 2e-4, -3e-4);
    double exact = box(hi) - 20e-6;  // the closed form at the centre used
    Eigen::Vector3d xs = x + q * o;
    PairGeometry g = query(cube, pose(q, x), ball, pose(Eigen::Quaterniond::Identity(), xs));
    INFO("pose " << i << ": exact " << exact << ", got " << g.h_m);
    CHECK(std::abs(g.h_m - exact) < kTol_m);
    Eigen::Vector3d nearest = o.cwiseMax(-half).cwiseMin(half);  // the box's closest point
    CHECK((g.n - q * (o - nearest).normalized()).norm() < 1e-6);
    check_consistent(g);
    PairGeometry r = swapped(ball, pose(Eigen::Quaterniond::Identity(), xs), cube, pose(q, x));
    CHECK(std::abs(r.h_m - exact) < kTol_m);
    CHECK((r.n + g.n).norm() < 1e-6);
  }
}

TEST_CASE("pair gap: a cube's edge pressed into a face, depth s/2 + s/sqrt(2) - offset", "[pair]") {
  Model a = model("cube", 100e-6), b = model("cube", 100e-6);
  const double s = cube_side(a);
  Eigen::Quaterniond edge(Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()));
  std::mt19937_64 rng(13);
  PairGapQuery query;
  for (double depth : {1e-9, 1e-7, 2e-6}) {
    Eigen::Quaterniond G = random_rotation(rng);
    Eigen::Vector3d xb(s / 2 + s / std::sqrt(2.0) - depth, 0, 0.1 * s);
    PairGeometry g = turned(query, a, Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(),
                            b, edge, xb, G);
    INFO("depth " << depth << ": h = " << g.h_m);
    CHECK(std::abs(g.h_m + depth) < 1e-9 * depth + 1e-18);
    CHECK((g.n - Eigen::Vector3d::UnitX()).norm() < 1e-9);
  }
}

TEST_CASE("pair gap: a sphere against irregular-a, the centre's distance to the hull minus R",
          "[pair]") {
  Model hull = model("irregular-a", 100e-6), ball = model("sphere", 30e-6);
  const auto& v = hull.shape->vertices_m;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  PairGapQuery query;
  for (int i = 0; i < 100; ++i) {
    Eigen::Quaterniond q = random_rotation(rng);
    Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    double t = hull.circumscribed_radius_m() + 15e-6 + 20e-6 * (u(rng) + 1);
    Eigen::Vector3d o = t * dir;  // the centre, in the hull's frame, outside it
    double to_hull = std::numeric_limits<double>::infinity();
    for (const auto& tri : hull.shape->triangles)
      to_hull = std::min(to_hull,
                         (geometry::closest_on_triangle(o, v[tri[0]], v[tri[1]], v[tri[2]]) - o)
                             .norm());
    Eigen::Vector3d x(3e-4, -1e-4, 2e-4);
    PairGeometry g =
        query(hull, pose(q, x), ball, pose(Eigen::Quaterniond::Identity(), x + q * o));
    INFO("pose " << i);
    CHECK(std::abs(g.h_m - (to_hull - 15e-6)) < kTol_m);
    check_consistent(g);
  }
  // The centre inside the hull (deep overlap): h = -(distance to the nearest face plane) - R.
  Eigen::Vector3d o(1e-6, -2e-6, 0.5e-6);
  double to_plane = std::numeric_limits<double>::infinity();
  for (const auto& tri : hull.shape->triangles) {
    Eigen::Vector3d n = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).normalized();
    to_plane = std::min(to_plane, n.dot(v[tri[0]] - o));
  }
  PairGeometry g = query(hull, pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero()),
                         ball, pose(Eigen::Quaterniond::Identity(), o));
  CHECK(std::abs(g.h_m + to_plane + 15e-6) < 1e-9 * to_plane);
}
