// The radial rules (radial_rule.hpp) against closed forms and a brute-force sum: a disc's
// projected area and its 1/h^3 integral, a tilted triangle's solid angle (Van Oosterom and
// Strackee), the 1/h^3 force vector of triangles with the foot of the perpendicular inside
// and outside them, and a sphere cap's solid angle and Derjaguin weight.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>

#include "physics/radial_rule.hpp"

using namespace bubbledem;
using Eigen::Vector3d;

namespace {
constexpr double R_b = 500e-6;

struct Sums {
  double scalar = 0;
  Vector3d vector = Vector3d::Zero();
};

Sums rule(const FlatTriangle& t, double h_min, double h_max, const std::function<double(double)>& k) {
  std::vector<GapNode> nodes;
  flat_triangle_nodes(t, Vector3d::Zero(), R_b, h_min, h_max, {}, nodes);
  Sums s;
  for (const auto& n : nodes) {
    s.scalar += k(n.h_m) * n.scalar_m2;
    s.vector += k(n.h_m) * n.vector_m2;
  }
  return s;
}

// The triangle cut into N^2 similar ones, each summed at its centroid: w = -n.m, m = p/|p|.
Sums brute(const FlatTriangle& t, int N, const std::function<double(double)>& k) {
  Sums s;
  Vector3d u = (t.b - t.a) / N, v = (t.c - t.a) / N;
  double area = 0.5 * u.cross(v).norm();
  auto add = [&](const Vector3d& p) {
    double r = p.norm(), w = -t.n.dot(p / r), kk = k(r - R_b);
    s.scalar += kk * w * area;
    s.vector += kk * w * area * (p / r);
  };
  for (int i = 0; i < N; ++i)
    for (int j = 0; i + j < N; ++j) {
      Vector3d p = t.a + i * u + j * v;
      add(p + (u + v) / 3);
      if (i + j < N - 1) add(p + 2 * (u + v) / 3);
    }
  return s;
}

// A triangle in the plane z = R_b + h_f (outward normal -z, facing the bubble below),
// turned by `tilt` rad about the y axis through `pivot`.
FlatTriangle triangle(double h_f, const Vector3d& c0, const Vector3d& c1, const Vector3d& c2,
                      double tilt = 0, const Vector3d& pivot = Vector3d::Zero()) {
  Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, Vector3d::UnitY()).toRotationMatrix();
  Vector3d lift(0, 0, R_b + h_f);
  auto place = [&](const Vector3d& c) { return Vector3d(pivot + R * (c - pivot) + lift); };
  return {place(c0), place(c1), place(c2), R * Vector3d(0, 0, -1)};
}

double inverse_cube(double h) { return 1 / (h * h * h); }
}  // namespace

TEST_CASE("flat-face rule: a disc cut from a large face by the range, in closed form", "[surface]") {
  // Foot inside, the range h_max well inside the triangle: the region is the disc
  // r <= R_b + h_max, where integral of w dA = 2 pi D (h_max - h_f),
  // integral of w m dA = 2 pi D^2 ln((R_b + h_max) / D) (-n) (-n = +z, towards the foot),
  // integral of w / h^3 dA = pi D (h_f^-2 - h_max^-2).
  const double h_f = 5e-9, h_max = 150e-9, D = R_b + h_f;
  FlatTriangle t = triangle(h_f, {-60e-6, -50e-6, 0}, {70e-6, -40e-6, 0}, {-5e-6, 80e-6, 0});
  Sums one = rule(t, h_f, h_max, [](double) { return 1.0; });
  // (The panels are in ln h, so even k = 1 is not a polynomial in the rule's variable: 1e-7.)
  CHECK(one.scalar == Approx(2 * std::numbers::pi * D * (h_max - h_f)).epsilon(1e-6));
  CHECK(one.vector.z() == Approx(2 * std::numbers::pi * D * D * std::log((R_b + h_max) / D)).epsilon(1e-6));
  CHECK(one.vector.head<2>().norm() < 1e-9 * std::abs(one.vector.z()));
  Sums cube = rule(t, h_f, h_max, inverse_cube);
  CHECK(cube.scalar == Approx(std::numbers::pi * D * (1 / (h_f * h_f) - 1 / (h_max * h_max))).epsilon(1e-5));
}

TEST_CASE("flat-face rule: a tilted triangle's solid angle (Van Oosterom and Strackee)", "[surface]") {
  // With k = 1/r^2 = 1/(R_b + h)^2, integral of k w dA = integral of D/r^3 dA: the solid
  // angle the triangle subtends at the bubble centre. The foot lies outside the triangle.
  FlatTriangle t = triangle(40e-9, {10e-6, -30e-6, 0}, {90e-6, 5e-6, 0}, {30e-6, 60e-6, 0}, 0.3);
  Sums s = rule(t, -1, 1, [](double h) { return 1 / ((R_b + h) * (R_b + h)); });
  Vector3d a = t.a.normalized(), b = t.b.normalized(), c = t.c.normalized();
  double omega = 2 * std::atan2(std::abs(a.dot(b.cross(c))), 1 + a.dot(b) + b.dot(c) + c.dot(a));
  CHECK(s.scalar == Approx(omega).epsilon(1e-5));
}

TEST_CASE("flat-face rule: 1/h^3 force and weight against a brute-force sum", "[surface]") {
  struct Case {
    const char* what;
    FlatTriangle t;
    double h_min;
  };
  // The smallest gap of a tilted triangle, on a fine grid (it lies on its boundary).
  auto min_gap = [](const FlatTriangle& t, int N) {
    double h = 1e300;
    for (int i = 0; i <= N; ++i)
      for (int j = 0; i + j <= N; ++j)
        h = std::min(h, (t.a + i * (t.b - t.a) / N + j * (t.c - t.a) / N).norm() - R_b);
    return h;
  };
  FlatTriangle inside = triangle(5e-9, {-20e-6, -15e-6, 0}, {25e-6, -10e-6, 0}, {-3e-6, 30e-6, 0});
  FlatTriangle outside = triangle(5e-9, {0, -5e-6, 0}, {45e-6, -10e-6, 0}, {20e-6, 30e-6, 0}, -0.02);
  const Case cases[] = {{"foot inside", inside, 5e-9}, {"foot outside, tilted", outside, min_gap(outside, 3000) - 1e-12}};
  for (const auto& c : cases) {
    INFO(c.what << ", smallest gap " << c.h_min);
    Sums r = rule(c.t, c.h_min, 1, inverse_cube);
    Sums b = brute(c.t, 1500, inverse_cube);
    CHECK(r.scalar == Approx(b.scalar).epsilon(2e-3));
    CHECK((r.vector - b.vector).norm() < 2e-3 * b.vector.norm());
    // The force's lean off the face normal (its in-plane part) is small but must be right.
    Vector3d lean_r = r.vector - r.vector.dot(c.t.n) * c.t.n, lean_b = b.vector - b.vector.dot(c.t.n) * c.t.n;
    CHECK((lean_r - lean_b).norm() < 0.02 * lean_b.norm() + 1e-6 * b.vector.norm());
  }
}

TEST_CASE("sphere-patch rule: the cap within range, its solid angle and its 1/h^3 weight", "[surface]") {
  // A sphere of r_e = 2 um above the bubble, its cone wide enough to hold the cap within the
  // range h_max. With k = 1/r^2 the integral of k w dA is the solid angle of that cap seen
  // from the bubble centre, 2 pi (1 - cos alpha), tan alpha = r_e sin psi_m / (D - r_e cos psi_m),
  // psi_m the cap's polar angle; the summed direction m points from the bubble centre
  // through the patch (+z: a pressure P < 0 then pulls the particle towards the bubble).
  const double r_e = 2e-6, h_v = 10e-9, h_max = 400e-9, D = R_b + h_v + r_e;
  SpherePatch s{Vector3d(0, 0, D), r_e, {}};
  for (int k = 0; k < 6; ++k) {  // a cone of half-angle 70 deg about -z, as six normals
    double a = k * std::numbers::pi / 3;
    s.cone.push_back(Vector3d(std::sin(70 * std::numbers::pi / 180) * std::cos(a),
                              std::sin(70 * std::numbers::pi / 180) * std::sin(a), -std::cos(70 * std::numbers::pi / 180)));
  }
  std::vector<GapNode> nodes;
  REQUIRE(sphere_patch_nodes(s, Vector3d::Zero(), R_b, h_max, {}, nodes));
  double omega = 0, weight3 = 0;
  Vector3d force = Vector3d::Zero();
  for (const auto& n : nodes) {
    omega += n.scalar_m2 / ((R_b + n.h_m) * (R_b + n.h_m));
    weight3 += n.scalar_m2 / std::pow(n.h_m, 3);
    force += n.vector_m2 / std::pow(n.h_m, 3);
  }
  double r_max = R_b + h_max;
  double cos_psi = (D * D + r_e * r_e - r_max * r_max) / (2 * r_e * D), sin_psi = std::sqrt(1 - cos_psi * cos_psi);
  double alpha = std::atan2(r_e * sin_psi, D - r_e * cos_psi);
  CHECK(omega == Approx(2 * std::numbers::pi * (1 - std::cos(alpha))).epsilon(1e-6));
  // Derjaguin for a sphere r_e against the bubble, the 1/h^3 weight's integral:
  // pi R* (h_v^-2 - h_max^-2) with R* = r_e R_b / (r_e + R_b), to O(h/r_e).
  double R_star = r_e * R_b / (r_e + R_b);
  CHECK(weight3 == Approx(std::numbers::pi * R_star * (1 / (h_v * h_v) - 1 / (h_max * h_max))).epsilon(0.02));
  CHECK(force.z() == Approx(weight3).epsilon(1e-3));  // m ~ +z over the small cap
  CHECK(force.head<2>().norm() < 1e-9 * std::abs(force.z()));
}

namespace {
// A cylinder patch's sums by its rule, and by brute force: the midpoint rule on an n_s x
// n_phi grid in (s, phi), dA = r_e ds dphi, w = max(0, -n.m).
Sums cylinder_rule(const CylinderPatch& c, double h_max, const std::function<double(double)>& k) {
  std::vector<GapNode> nodes;
  cylinder_patch_nodes(c, Vector3d::Zero(), R_b, h_max, {}, nodes);
  Sums s;
  for (const auto& n : nodes) {
    s.scalar += k(n.h_m) * n.scalar_m2;
    s.vector += k(n.h_m) * n.vector_m2;
  }
  return s;
}

Sums cylinder_brute(const CylinderPatch& c, int n_s, int n_phi, double h_max,
                    const std::function<double(double)>& k) {
  Sums s;
  const double ds = c.length / n_s, dphi = c.angle / n_phi, dA = c.radius * ds * dphi;
  for (int j = 0; j < n_phi; ++j) {
    double phi = (j + 0.5) * dphi;
    Vector3d n = std::cos(phi) * c.n1 + std::sin(phi) * c.b;
    for (int i = 0; i < n_s; ++i) {
      Vector3d p = c.a + (i + 0.5) * ds * c.e + c.radius * n;
      double r = p.norm(), h = r - R_b, w = -n.dot(p / r);
      if (w <= 0 || h > h_max) continue;
      s.scalar += k(h) * w * dA;
      s.vector += k(h) * w * dA * (p / r);
    }
  }
  return s;
}

// An edge of length L whose axis passes r_e + h_axis above the bubble's top (its gap there
// h_axis), turned by `tilt` about the y axis through that point (negative: rising along the
// edge), its start `offset` - L/2 before that point; its normals from -z turned by -/+
// half_angle about the axis, and then by `roll`.
CylinderPatch edge(double r_e, double h_axis, double L, double tilt, double half_angle,
                   double roll = 0, double offset = 0) {
  Eigen::Matrix3d T = Eigen::AngleAxisd(tilt, Vector3d::UnitY()).toRotationMatrix();
  Vector3d e = T * Vector3d::UnitX(), centre(0, 0, R_b + h_axis + r_e);
  Eigen::Matrix3d turn = Eigen::AngleAxisd(roll - half_angle, e).toRotationMatrix();
  Vector3d n1 = turn * (T * Vector3d(0, 0, -1));
  Vector3d b = e.cross(n1);
  return {centre + (offset - 0.5 * L) * e, e, n1, b, L, r_e, 2 * half_angle};
}
}  // namespace

TEST_CASE("cylinder-patch rule: a long edge parallel to the bubble is Derjaguin's elliptic gap",
          "[surface]") {
  // The gap near the edge's nearest line is h0 + x^2 / 2R_x + y^2 / 2R_y with R_x = r_e R_b /
  // (r_e + R_b) across it and R_y = R_b along it, so the integral of w / h^3 dA is
  // pi sqrt(R_x R_y) (h0^-2 - h_max^-2) to O(h / r_e), and the force points along +z.
  const double r_e = 2e-6, h0 = 10e-9, h_max = 300e-9;
  CylinderPatch c = edge(r_e, h0, 200e-6, 0, 1.2);
  Sums s = cylinder_rule(c, h_max, inverse_cube);
  double Rx = r_e * R_b / (r_e + R_b), Ry = R_b;
  CHECK(s.scalar == Approx(std::numbers::pi * std::sqrt(Rx * Ry) * (1 / (h0 * h0) - 1 / (h_max * h_max))).epsilon(0.02));
  CHECK(s.vector.z() == Approx(s.scalar).epsilon(1e-3));
  CHECK(s.vector.head<2>().norm() < 1e-6 * s.vector.norm());
}

TEST_CASE("cylinder-patch rule: 1/h^3 and 1/r^2 sums against brute force", "[surface]") {
  // Edges parallel, tilted (the foot of the bubble centre on the axis beyond the edge's end:
  // circles wider than the facing strip in the rule's plane), rolled so that a face normal
  // clips the patch, and offset along their axis.
  struct Case {
    const char* what;
    CylinderPatch c;
    double h_max;
  };
  const double r_e = 2e-6;
  const Case cases[] = {
      {"parallel, 20 nm", edge(r_e, 20e-9, 60e-6, 0, 0.8), 600e-9},
      {"parallel, rolled past a face normal", edge(r_e, 20e-9, 60e-6, 0, 0.6, 0.9), 600e-9},
      {"parallel, one end in range", edge(r_e, 20e-9, 60e-6, 0, 0.8, 0, 29e-6), 600e-9},
      {"rising 0.01 rad", edge(r_e, 20e-9, 60e-6, -0.01, 0.8, 0.1, 29e-6), 1e-6},
      {"rising 0.3 rad, r_e 0.5 um", edge(0.5e-6, 30e-9, 40e-6, -0.3, 1.0, -0.2, 20e-6), 1e-6},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    for (auto [name, k] : {std::pair<const char*, std::function<double(double)>>{"1/h^3", inverse_cube},
                           {"1/r^2", [](double h) { return 1 / ((R_b + h) * (R_b + h)); }}}) {
      INFO(name);
      Sums r = cylinder_rule(c.c, c.h_max, k);
      Sums b = cylinder_brute(c.c, 3000, 1000, c.h_max, k);
      REQUIRE(b.scalar > 0);
      CHECK(r.scalar == Approx(b.scalar).epsilon(2e-3));
      CHECK((r.vector - b.vector).norm() < 2e-3 * b.vector.norm());
    }
  }
}
