// Quadrature points on a particle's surface for the regularized Stokeslets
// (bubbledem/physics/stokeslet_resistance.hpp): longest-edge bisection of the analytic sphere's
// icosahedron or of a hull's triangles, down to the spacing rule.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/stokeslet_resistance.hpp"

namespace bubbledem {
namespace {

using Vec = Eigen::Vector3d;
// A triangle is split while its longest edge exceeds kEdgeOverSpacing times the rule's spacing
// at its centroid; after bisection the triangles' areas are then about the spacing squared.
constexpr double kEdgeOverSpacing = 1.5;
constexpr int kMaxDepth = 40;

// The surface being refined: flat triangles, or a sphere's (centre, radius > 0).
struct Refiner {
  const SpacingRule& rule;
  Vec centre = Vec::Zero();
  double radius = 0;  // 0: flat
  SurfaceQuadrature out;

  Vec on_surface(const Vec& x) const {
    return radius > 0 ? Vec(centre + radius * (x - centre).normalized()) : x;
  }
  // The spherical triangle's area (Van Oosterom & Strackee 1983), or the flat one's.
  double area(const Vec& a, const Vec& b, const Vec& c) const {
    if (radius == 0) return 0.5 * (b - a).cross(c - a).norm();
    const Vec u = (a - centre) / radius, v = (b - centre) / radius, w = (c - centre) / radius;
    const double omega = 2 * std::atan2(std::abs(u.dot(v.cross(w))), 1 + u.dot(v) + v.dot(w) + w.dot(u));
    return omega * radius * radius;
  }
  void split(const Vec& a, const Vec& b, const Vec& c, int depth) {
    const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
    const Vec centroid = on_surface((a + b + c) / 3);
    if (depth >= kMaxDepth || std::max({ab, bc, ca}) <= kEdgeOverSpacing * rule.at(centroid)) {
      if (static_cast<int>(out.points.size()) >= rule.max_points)
        throw InputError(fmt::format("surface quadrature: more than max_points = {} points at this spacing "
                                     "(background {:g} m, {:g} times the height above the wall)",
                                     rule.max_points, rule.background_m, rule.grading));
      out.points.push_back(centroid);
      out.weights.push_back(area(a, b, c));
      return;
    }
    if (ab >= bc && ab >= ca) return halve(a, b, c, depth);
    if (bc >= ca) return halve(b, c, a, depth);
    halve(c, a, b, depth);
  }
  // Bisects the edge ab (the longest).
  void halve(const Vec& a, const Vec& b, const Vec& c, int depth) {
    const Vec m = on_surface((a + b) / 2);
    split(a, m, c, depth + 1);
    split(m, b, c, depth + 1);
  }
};

void check_rule(const SpacingRule& rule, const char* what) {
  if (!(rule.background_m > 0) || !(rule.grading > 0))
    throw InputError(fmt::format("{} quadrature: the background spacing ({:g} m) and the grading ({:g}) "
                                 "must be positive", what, rule.background_m, rule.grading));
}

}  // namespace

double SpacingRule::at(const Eigen::Vector3d& x) const {
  if (!wall_z) return background_m;
  return std::min(background_m, grading * (x.z() - *wall_z));
}

double SurfaceQuadrature::area() const {
  double s = 0;
  for (double w : weights) s += w;
  return s;
}

double SurfaceQuadrature::spacing() const {
  return points.empty() ? 0 : std::sqrt(area() / static_cast<double>(points.size()));
}

double background_spacing(double area_m2, int points) { return std::sqrt(area_m2 / std::max(points, 1)); }

SurfaceQuadrature sphere_quadrature(const Eigen::Vector3d& centre, double radius, const SpacingRule& rule) {
  check_rule(rule, "sphere");
  if (!(radius > 0)) throw InputError(fmt::format("sphere quadrature: radius {:g} m must be positive", radius));
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec> v = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                        {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (auto& x : v) x = centre + radius * x.normalized();
  const int faces[20][3] = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11},
                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},  {3, 6, 8},  {3, 8, 9},
                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},  {9, 8, 1}};
  Refiner r{rule, centre, radius, {}};
  for (const auto& f : faces) r.split(v[f[0]], v[f[1]], v[f[2]], 0);
  return r.out;
}

SurfaceQuadrature hull_quadrature(const std::vector<Eigen::Vector3d>& vertices,
                                  const std::vector<std::array<int, 3>>& triangles, const SpacingRule& rule) {
  check_rule(rule, "hull");
  if (triangles.empty()) throw InputError("hull quadrature: the hull has no triangles");
  Refiner r{rule, Vec::Zero(), 0, {}};
  for (const auto& [a, b, c] : triangles) r.split(vertices[a], vertices[b], vertices[c], 0);
  return r.out;
}

}  // namespace bubbledem
