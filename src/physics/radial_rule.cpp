// The flat triangle's radial rule (radial_rule.hpp): the triangle as three signed fans
// about the perpendicular's foot, and its nodes. The sphere patch's rule is in
// radial_sphere.cpp, the cylinder patch's in radial_cylinder.cpp, their shared pieces in
// radial_quadrature.cpp.
#include "physics/radial_rule.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/radial_quadrature.hpp"

namespace bubbledem {

using namespace radial;  // the rules' shared pieces (radial_quadrature.hpp)

namespace {

Fan make_fan(const Vector2d& P, const Vector2d& Q, double orientation) {
  Fan f;
  Vector2d e = Q - P;
  double cross = P.x() * Q.y() - P.y() * Q.x(), len = e.norm();
  f.d = std::abs(cross) / len;
  if (f.d <= 1e-12 * (P.norm() + Q.norm())) return f;  // F on the line: no area
  f.normal = (P - (P.dot(e) / (len * len)) * e).normalized();
  f.tangent = Vector2d(-f.normal.y(), f.normal.x());
  f.sign = (cross > 0 ? 1 : -1) * orientation;
  f.lo = angle_of(P, f.normal, f.tangent);
  f.hi = angle_of(Q, f.normal, f.tangent);
  if (f.hi.a < f.lo.a) std::swap(f.lo, f.hi);
  return f;
}

// A convex polygon about the axis (the origin of its plane), as its signed fans, with the
// radii where Theta kinks (the fans' line distances and the corners) and its nearest and
// farthest radius.
struct Polygon {
  std::vector<Fan> fans;
  std::vector<double> kink_radii;
  double rho_min = 0, rho_max = 0;
};

Polygon make_polygon(const std::vector<Vector2d>& P) {
  Polygon g;
  double area2 = 0;
  for (size_t i = 0; i < P.size(); ++i) {
    const Vector2d &a = P[i], &b = P[(i + 1) % P.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  double orientation = area2 > 0 ? 1 : -1;
  bool inside = true;
  g.rho_min = 1e300;
  for (size_t i = 0; i < P.size(); ++i) {
    const Vector2d &a = P[i], &b = P[(i + 1) % P.size()];
    Fan f = make_fan(a, b, orientation);
    if (f.sign != 0) g.kink_radii.push_back(f.d);
    if ((a.x() * b.y() - a.y() * b.x()) * orientation < 0) inside = false;
    g.fans.push_back(f);
    g.kink_radii.push_back(a.norm());
    g.rho_max = std::max(g.rho_max, a.norm());
    Vector2d e = b - a;  // the origin's distance from the edge
    double t = std::clamp(-a.dot(e) / std::max(e.squaredNorm(), 1e-300), 0.0, 1.0);
    g.rho_min = std::min(g.rho_min, (a + t * e).norm());
  }
  if (inside) g.rho_min = 0;
  return g;
}

void arcs_at(const Polygon& g, double rho, double& theta, Vector2d& v) {
  theta = 0;
  v = Vector2d::Zero();
  for (const Fan& f : g.fans)
    if (f.sign != 0) add_arcs(f, rho > f.d ? f.d / rho : 1, theta, v);
}

}  // namespace

void flat_triangle_nodes(const FlatTriangle& t, const Vector3d& o, double R_b, double h_min,
                         double h_max, const std::vector<double>& breaks,
                         std::vector<GapNode>& out) {
  const double D = t.n.dot(o - t.a);  // the plane's distance from o (positive: facing)
  if (D <= 0) return;
  const Vector3d nu = -t.n, foot = o - D * t.n;
  const double h_foot = D - R_b;
  const Vector3d u1 = t.n.unitOrthogonal(), u2 = t.n.cross(u1);
  auto plane = [&](const Vector3d& p) { return Vector2d((p - foot).dot(u1), (p - foot).dot(u2)); };
  Polygon g = make_polygon({plane(t.a), plane(t.b), plane(t.c)});
  // The gap at in-plane radius rho, without cancellation: h_foot + rho^2 / (r + D).
  auto gap = [&](double rho) { return h_foot + rho * rho / (std::hypot(D, rho) + D); };

  h_min = std::max(h_min, h_foot);  // no point of the plane is nearer
  double h_top = std::min(gap(g.rho_max), h_max);
  if (h_top <= h_min) return;
  std::vector<double> kinks = breaks;
  for (double k : g.kink_radii) kinks.push_back(gap(k));
  gap_integral(h_min, h_top, kinks, [&](double h, double dh) {
    double r = R_b + h, rho = std::sqrt(std::max(0.0, (h - h_foot) * (r + D)));
    double theta;
    Vector2d v;
    arcs_at(g, rho, theta, v);
    if (theta <= 0) return;
    GapNode node;
    node.h_m = h;
    node.scalar_m2 = dh * D * theta;
    node.vector_m2 = (dh * D / r) * (D * theta * nu + rho * (v.x() * u1 + v.y() * u2));
    out.push_back(node);
  });
}

}  // namespace bubbledem
