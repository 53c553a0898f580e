#include "bubbledem/physics/flat_face_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bubbledem {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// 8-point Gauss-Legendre on [-1, 1] (half of it: the nodes are symmetric).
constexpr std::array<double, 4> kNode = {0.1834346424956498, 0.5255324099163290,
                                         0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kWeight = {0.3626837833783620, 0.3137066458778873,
                                           0.2223810344533745, 0.1012285362903763};

// The rule on a panel of unit width in the variable u in [0, 1], mapped by
// h = (1 - cos pi u) / 2: node positions and weights (dh/du included).
struct PanelRule {
  std::array<double, 8> at{}, weight{};
  PanelRule() {
    for (int j = 0; j < 8; ++j) {
      double x = j < 4 ? -kNode[3 - j] : kNode[j - 4], w = kWeight[j < 4 ? 3 - j : j - 4];
      double u = 0.5 * (x + 1);
      at[j] = 0.5 * (1 - std::cos(kPi * u));
      weight[j] = 0.5 * kPi * std::sin(kPi * u) * 0.5 * w;
    }
  }
};

struct Angle {
  double a = 0, s = 0, c = 1;  // the angle and its sine and cosine
};

// The fan (F, P, Q) with F at the origin: the wedge of angles [lo, hi] measured from the
// normal of the line PQ, which lies at distance d; sign: +-1 as the fan adds to or takes
// from the triangle, 0 for a fan of no area (F on the line).
struct Fan {
  Vector2d normal, tangent;
  double d = 0, sign = 0;
  Angle lo, hi;
};

Angle angle_of(const Vector2d& p, const Vector2d& normal, const Vector2d& tangent) {
  double c = p.dot(normal), s = p.dot(tangent), len = std::hypot(c, s);
  return {std::atan2(s, c), s / len, c / len};
}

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

// The fan's part of the circle of radius rho: the wedge less |angle| < arccos(d / rho).
void add_arcs(const Fan& f, double rho, double& theta, Vector2d& v) {
  Angle minus, plus;  // -alpha and alpha
  if (rho > f.d) {
    double c = f.d / rho, s = std::sqrt(std::max(0.0, 1 - c * c));
    minus = {-std::acos(c), -s, c};
    plus = {-minus.a, s, c};
  }
  auto arc = [&](const Angle& t1, const Angle& t2) {
    if (t2.a <= t1.a) return;
    theta += f.sign * (t2.a - t1.a);
    v += f.sign * ((t2.s - t1.s) * f.normal + (t1.c - t2.c) * f.tangent);
  };
  arc(f.lo, f.hi.a < minus.a ? f.hi : minus);
  arc(f.lo.a > plus.a ? f.lo : plus, f.hi);
}

// The panel ends: h_min, h_top, every break and kink between, and doublings of the gap from
// the smallest positive of h_min and the breaks.
std::vector<double> panel_ends(double h_min, double h_top, std::vector<double> kinks) {
  double start = h_min > 0 ? h_min : h_top;
  for (double k : kinks)
    if (k > 0) start = std::min(start, k);
  for (double h = start; h < h_top && h > 0; h *= 2) kinks.push_back(h);
  kinks.push_back(h_min);
  kinks.push_back(h_top);
  std::vector<double> ends;
  for (double k : kinks)
    if (k >= h_min && k <= h_top) ends.push_back(k);
  std::sort(ends.begin(), ends.end());
  auto close = [&](double x, double y) { return y - x <= 1e-12 * (std::abs(y) + 1e-30); };
  ends.erase(std::unique(ends.begin(), ends.end(), close), ends.end());
  return ends;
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
  const std::array<Vector2d, 3> P = {plane(t.a), plane(t.b), plane(t.c)};
  Vector2d ab = P[1] - P[0], ac = P[2] - P[0];
  double orientation = ab.x() * ac.y() - ab.y() * ac.x() > 0 ? 1 : -1;
  // The gap at in-plane radius rho, without cancellation: h_foot + rho^2 / (r + D).
  auto gap = [&](double rho) { return h_foot + rho * rho / (std::hypot(D, rho) + D); };

  h_min = std::max(h_min, h_foot);  // no point of the plane is nearer
  std::array<Fan, 3> fans;
  std::vector<double> kinks = breaks;
  double h_top = -1e300;
  for (int i = 0; i < 3; ++i) {
    fans[i] = make_fan(P[i], P[(i + 1) % 3], orientation);
    if (fans[i].sign != 0) kinks.push_back(gap(fans[i].d));
    h_top = std::max(h_top, gap(P[i].norm()));
    kinks.push_back(gap(P[i].norm()));
  }
  h_top = std::min(h_top, h_max);
  if (h_top <= h_min) return;

  static const PanelRule panel;
  std::vector<double> ends = panel_ends(h_min, h_top, kinks);
  for (size_t k = 0; k + 1 < ends.size(); ++k) {
    double ha = ends[k], width = ends[k + 1] - ends[k];
    for (int j = 0; j < 8; ++j) {
      double h = ha + width * panel.at[j], dh = width * panel.weight[j];
      double r = R_b + h, rho = std::sqrt(std::max(0.0, (h - h_foot) * (r + D)));
      double theta = 0;
      Vector2d v = Vector2d::Zero();
      for (const Fan& f : fans)
        if (f.sign != 0) add_arcs(f, rho, theta, v);
      if (theta <= 0) continue;
      GapNode node;
      node.h_m = h;
      node.scalar_m2 = dh * D * theta;
      node.vector_m2 = (dh * D / r) * (D * theta * nu + rho * (v.x() * u1 + v.y() * u2));
      out.push_back(node);
    }
  }
}

}  // namespace bubbledem
