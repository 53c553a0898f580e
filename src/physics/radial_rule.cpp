#include "bubbledem/physics/radial_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "bubbledem/physics/forces.hpp"

namespace bubbledem {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

using forces::kPi;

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

// The fan's part of the circle about the axis: its wedge [lo, hi] (hi - lo < pi, lo in
// (-pi, pi]) less the angles within alpha = arccos(c) of the line's normal (mod 2 pi), with
// c = d / rho on a plane (d the line's distance, rho the circle's radius), tan(delta) cot(psi)
// on a sphere (delta the great circle's angular distance, psi the circle's polar angle).
void add_arcs(const Fan& f, double c, double& theta, Vector2d& v) {
  Angle minus, plus, wrap{2 * kPi, 0, 1};  // -alpha, alpha and 2 pi - alpha
  if (c < 1) {
    c = std::max(c, -1.0);
    double s = std::sqrt(std::max(0.0, 1 - c * c)), alpha = std::acos(c);
    minus = {-alpha, -s, c};
    plus = {alpha, s, c};
    wrap = {2 * kPi - alpha, -s, c};
  }
  auto arc = [&](const Angle& t1, const Angle& t2) {
    if (t2.a <= t1.a) return;
    theta += f.sign * (t2.a - t1.a);
    v += f.sign * ((t2.s - t1.s) * f.normal + (t1.c - t2.c) * f.tangent);
  };
  arc(f.lo, f.hi.a < minus.a ? f.hi : minus);
  arc(f.lo.a > plus.a ? f.lo : plus, f.hi.a < wrap.a ? f.hi : wrap);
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

// Gauss points of the gap integral from h_min to h_top; `node(h, dh)` adds one.
template <class Node>
void gap_integral(double h_min, double h_top, const std::vector<double>& kinks, Node node) {
  static const PanelRule panel;
  std::vector<double> ends = panel_ends(h_min, h_top, kinks);
  for (size_t k = 0; k + 1 < ends.size(); ++k) {
    double ha = ends[k], width = ends[k + 1] - ends[k];
    for (int j = 0; j < 8; ++j) node(ha + width * panel.at[j], width * panel.weight[j]);
  }
}

// The spherical fan (u0, P, Q) on the unit sphere about u0 (basis e1, e2 of the plane
// normal to it): the great circle through P and Q at angular distance delta from u0, d =
// tan(delta), its nearest point's azimuth as the normal; the wedge from P's azimuth to Q's.
Fan make_sphere_fan(const Vector3d& u0, const Vector3d& e1, const Vector3d& e2, const Vector3d& P,
                    const Vector3d& Q, double orientation) {
  Fan f;
  Vector3d N = P.cross(Q);
  double len = N.norm();
  if (len < 1e-15) return f;
  N /= len;
  double s = u0.dot(N);
  Vector3d q = u0 - s * N;  // towards the great circle's point nearest u0
  double qn = q.norm();
  f.d = qn > 1e-300 ? std::abs(s) / qn : 1e300;
  if (f.d <= 1e-12) return f;  // u0 on the great circle: no area
  Vector2d nq(q.dot(e1), q.dot(e2));
  f.normal = nq.norm() > 0 ? nq.normalized() : Vector2d(1, 0);
  f.tangent = Vector2d(-f.normal.y(), f.normal.x());
  f.sign = (s > 0 ? 1 : -1) * orientation;
  f.lo = angle_of(Vector2d(P.dot(e1), P.dot(e2)), f.normal, f.tangent);
  f.hi = angle_of(Vector2d(Q.dot(e1), Q.dot(e2)), f.normal, f.tangent);
  double span = f.hi.a - f.lo.a;
  if (span > kPi) span -= 2 * kPi;
  if (span <= -kPi) span += 2 * kPi;
  if (span < 0) std::swap(f.lo, f.hi), span = -span;
  f.hi.a = f.lo.a + span;  // may pass pi: the wedge is contiguous
  return f;
}

double angle_between(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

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

bool sphere_patch_nodes(const SpherePatch& s, const Vector3d& o, double R_b, double h_max,
                        const std::vector<double>& breaks, std::vector<GapNode>& out) {
  const Vector3d to_o = o - s.centre;
  const double D = to_o.norm(), r_e = s.radius;
  const Vector3d u0 = to_o / D, e1 = u0.unitOrthogonal(), e2 = u0.cross(e1);
  const double h_near = D - r_e - R_b;  // at psi = 0, the normal towards o
  // 1 - cos psi at gap h, and the gap at polar angle psi, without cancellation:
  // r^2 = (D - r_e)^2 + 2 r_e D (1 - cos psi).
  auto one_minus_cos = [&](double h) { return (h - h_near) * (R_b + h + D - r_e) / (2 * r_e * D); };
  auto gap = [&](double psi) {
    double omc = 2 * std::pow(std::sin(0.5 * psi), 2);
    double r = std::sqrt((D - r_e) * (D - r_e) + 2 * r_e * D * omc);
    return h_near + 2 * r_e * D * omc / (r + D - r_e);
  };
  const auto& C = s.cone;
  const size_t n = C.size();
  if (n < 3) return false;
  Vector3d axis = Vector3d::Zero(), turn = Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) axis += C[i], turn += C[i].cross(C[(i + 1) % n]);
  double orientation = turn.dot(axis) > 0 ? 1 : -1;
  std::vector<Fan> fans;
  std::vector<double> kinks = breaks;
  bool inside = true;
  double psi_min = kPi, psi_max = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vector3d &P = C[i], &Q = C[(i + 1) % n];
    Fan f = make_sphere_fan(u0, e1, e2, P, Q, orientation);
    if (u0.dot(P.cross(Q)) * orientation < 0) inside = false;
    double to_P = angle_between(u0, P);
    psi_max = std::max(psi_max, to_P);
    // The arc's nearest point to u0: the great circle's, if it lies on the arc.
    Vector3d N = P.cross(Q).normalized(), q = (u0 - u0.dot(N) * N).normalized();
    bool on_arc = P.cross(q).dot(N) >= 0 && q.cross(Q).dot(N) >= 0;
    psi_min = std::min({psi_min, to_P, on_arc ? angle_between(u0, q) : kPi});
    if (f.sign != 0) kinks.push_back(gap(std::atan(f.d)));
    kinks.push_back(gap(to_P));
    fans.push_back(f);
  }
  if (inside) psi_min = 0;
  double h_min = gap(psi_min), h_top = std::min({gap(psi_max), h_max, gap(std::acos(r_e / D))});
  if (h_top <= h_min) return true;
  gap_integral(h_min, h_top, kinks, [&](double h, double dh) {
    double omc = std::max(0.0, one_minus_cos(h)), cos_psi = 1 - omc;
    double sin_psi = std::sqrt(std::max(0.0, omc * (2 - omc)));
    double facing = D * cos_psi - r_e;  // r times the facing weight w
    if (facing <= 0) return;
    double theta = 0;
    Vector2d v = Vector2d::Zero();
    for (const Fan& f : fans)
      if (f.sign != 0) add_arcs(f, sin_psi > 0 ? f.d * cos_psi / sin_psi : 1, theta, v);
    if (theta <= 0) return;
    double r = R_b + h, f = dh * (r_e / D) * facing;
    GapNode node;
    node.h_m = h;
    node.scalar_m2 = f * theta;
    node.vector_m2 = (f / r) * ((r_e * cos_psi - D) * theta * u0 + r_e * sin_psi * (v.x() * e1 + v.y() * e2));
    out.push_back(node);
  });
  return true;
}

}  // namespace bubbledem
