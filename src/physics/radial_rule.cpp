#include "bubbledem/physics/radial_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "bubbledem/physics/forces.hpp"
#include "bubbledem/physics/gauss_legendre.hpp"

namespace bubbledem {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

using forces::kPi;

// Points per gap panel and per arc (cylinder patches whose circles are wider than their
// facing strip), and the growth of the gap between panel ends.
constexpr int kPanelPoints = 8, kArcPoints = 4;
constexpr double kPanelGrowth = 8;

// The rule on a panel of unit width: positions t = (1 - cos pi u) / 2 of the Gauss points u
// in [0, 1], and weights (dt/du included). The map absorbs square-root kinks at the ends.
struct PanelRule {
  std::array<double, kPanelPoints> at{}, weight{};
  PanelRule() {
    for (int j = 0; j < kPanelPoints; ++j) {
      double u = 0.5 * (Gauss<kPanelPoints>::x[j] + 1);
      at[j] = 0.5 * (1 - std::cos(kPi * u));
      weight[j] = 0.5 * kPi * std::sin(kPi * u) * 0.5 * Gauss<kPanelPoints>::w[j];
    }
  }
};

struct Angle {
  double a, s, c;  // the angle and its sine and cosine
};

// The fan (F, P, Q) with F at the origin: the wedge of angles [lo, hi] measured from the
// normal of the line PQ, which lies at distance d; sign: +-1 as the fan adds to or takes
// from the triangle, 0 for a fan of no area (F on the line).
struct Fan {
  Vector2d normal, tangent;
  double d = 0, sign = 0;
  Angle lo{0, 0, 1}, hi{0, 0, 1};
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
// `arc(t1, t2)` gets each arc's ends in the fan's frame (angles from its line's normal).
template <class Arc>
void for_each_arc(const Fan& f, double c, Arc arc) {
  Angle minus{0, 0, 1}, plus{0, 0, 1}, wrap{2 * kPi, 0, 1};  // -alpha, alpha and 2 pi - alpha
  if (c < 1) {
    c = std::max(c, -1.0);
    double s = std::sqrt(std::max(0.0, 1 - c * c)), alpha = std::acos(c);
    minus = {-alpha, -s, c};
    plus = {alpha, s, c};
    wrap = {2 * kPi - alpha, -s, c};
  }
  auto clipped = [&](const Angle& t1, const Angle& t2) {
    if (t2.a > t1.a) arc(t1, t2);
  };
  clipped(f.lo, f.hi.a < minus.a ? f.hi : minus);
  clipped(f.lo.a > plus.a ? f.lo : plus, f.hi.a < wrap.a ? f.hi : wrap);
}

// The arcs' signed angle theta and signed integral v of the unit radial vector.
void add_arcs(const Fan& f, double c, double& theta, Vector2d& v) {
  for_each_arc(f, c, [&](const Angle& t1, const Angle& t2) {
    theta += f.sign * (t2.a - t1.a);
    v += f.sign * ((t2.s - t1.s) * f.normal + (t1.c - t2.c) * f.tangent);
  });
}

// The panel ends: h_min, h_top, every break and kink between, and the gap's steps by
// kPanelGrowth from the smallest positive of h_min and the breaks.
std::vector<double> panel_ends(double h_min, double h_top, std::vector<double> kinks) {
  double start = h_min > 0 ? h_min : h_top;
  for (double k : kinks)
    if (k > 0) start = std::min(start, k);
  for (double h = start; h < h_top && h > 0; h *= kPanelGrowth) kinks.push_back(h);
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

// Gauss points of the gap integral from h_min to h_top; `node(h, dh)` adds one. A panel
// [h_a, h_b] takes them in ln h, ln h = ln h_a + t ln(h_b / h_a), where the kernels' powers of
// h are smooth (8 points over a factor 8 of a 1/h^3 kernel with square-root kinks at the ends:
// within 1e-5), or in h where h_a <= 0.
template <class Node>
void gap_integral(double h_min, double h_top, const std::vector<double>& kinks, Node node) {
  static const PanelRule panel;
  std::vector<double> ends = panel_ends(h_min, h_top, kinks);
  for (size_t k = 0; k + 1 < ends.size(); ++k) {
    double ha = ends[k], hb = ends[k + 1];
    if (ha > 0) {
      double span = std::log(hb / ha);
      for (int j = 0; j < kPanelPoints; ++j) {
        double h = ha * std::exp(span * panel.at[j]);
        node(h, h * span * panel.weight[j]);
      }
    } else {
      for (int j = 0; j < kPanelPoints; ++j) node(ha + (hb - ha) * panel.at[j], (hb - ha) * panel.weight[j]);
    }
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

// A cylinder patch's frame about the bubble centre o, and its rectangle in the plane
// (sigma, eta) (radial_rule.hpp).
struct CylinderFrame {
  Vector3d e, u0, v0;       // the axis, the direction towards o and e x u0's sense of psi
  double q = 0, r_e = 0;    // the axis's distance from o; the radius
  double sigma0 = 0, sigma1 = 0, eta0 = 0, eta1 = 0;
  double x_top = 0;         // the largest x = eta^2 / (4 r_e q) in the rectangle
  bool facing = false;
};

CylinderFrame cylinder_frame(const CylinderPatch& c, const Vector3d& o) {
  CylinderFrame f;
  f.e = c.e, f.r_e = c.radius;
  const double s_f = (o - c.a).dot(c.e);
  const Vector3d to_o = o - (c.a + s_f * c.e);
  f.q = to_o.norm();
  if (f.q <= f.r_e) return f;
  f.u0 = to_o / f.q;
  const double cos_dir = f.u0.dot(c.n1), sin_dir = f.u0.dot(c.b);
  f.v0 = cos_dir * c.b - sin_dir * c.n1;  // n(phi) = cos psi u0 + sin psi v0, psi = phi - phi_dir
  const double phi_dir = std::atan2(sin_dir, cos_dir), psi_face = std::acos(f.r_e / f.q);
  // The patch's psi in [-phi_dir, angle - phi_dir] (mod 2 pi) within the facing |psi| <
  // psi_face: one interval, both being shorter than pi.
  double lo = 0, hi = 0;
  for (double shift : {0.0, -2 * kPi, 2 * kPi}) {
    lo = std::max(shift - phi_dir, -psi_face), hi = std::min(shift + c.angle - phi_dir, psi_face);
    if (hi > lo) break;
  }
  if (hi <= lo) return f;
  const double scale = 2 * std::sqrt(f.r_e * f.q);
  f.eta0 = scale * std::sin(0.5 * lo), f.eta1 = scale * std::sin(0.5 * hi);
  f.sigma0 = -s_f, f.sigma1 = c.length - s_f;
  f.x_top = std::max(f.eta0 * f.eta0, f.eta1 * f.eta1) / (4 * f.r_e * f.q);
  f.facing = true;
  return f;
}

// The angular integrals at one radius rho of the (sigma, eta) plane, over the arcs there:
// of G, G sigma, G (r_e cos psi - q) and G r_e sin psi (radial_rule.hpp).
struct ArcSums {
  double g = 0, g_sigma = 0, g_u = 0, g_v = 0;
};

// Arcs of a circle, their ends' angles increasing (hi.a - lo.a <= 2 pi).
struct Arc {
  Angle lo, hi;
};
struct Arcs {
  std::array<Arc, 6> arc;  // a circle in a rectangle: 4 at most, and one cut at chi = 0
  int n = 0;
};

Angle shifted(Angle t, double by) {
  t.a += by;
  return t;
}

// The arcs of `in` within y (its turns by -2 pi, 0, 2 pi).
void intersect(const Arcs& in, const Arc& y, Arcs& out) {
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const Arc& x = in.arc[i];
    for (double shift : {-2 * kPi, 0.0, 2 * kPi}) {
      Angle lo = y.lo.a + shift > x.lo.a ? shifted(y.lo, shift) : x.lo;
      Angle hi = y.hi.a + shift < x.hi.a ? shifted(y.hi, shift) : x.hi;
      if (hi.a > lo.a && out.n < static_cast<int>(out.arc.size())) out.arc[out.n++] = {lo, hi};
    }
  }
}

// The arcs of the circle of radius rho about the origin inside the rectangle [sigma0,
// sigma1] x [eta0, eta1] of the plane (sigma, eta), chi measured from the sigma axis. Each
// side that cuts the circle keeps one arc, with its ends' sines and cosines exact.
Arcs rectangle_arcs(const CylinderFrame& f, double rho) {
  Arcs arcs;
  if (f.sigma0 >= rho || f.sigma1 <= -rho || f.eta0 >= rho || f.eta1 <= -rho) return arcs;
  arcs.arc[arcs.n++] = {{0, 0, 1}, {2 * kPi, 0, 1}};  // the whole circle
  Arcs cut;
  auto keep = [&](const Arc& a) {
    intersect(arcs, a, cut);
    std::swap(arcs.n, cut.n);
    std::swap_ranges(cut.arc.begin(), cut.arc.begin() + std::max(arcs.n, cut.n), arcs.arc.begin());
  };
  if (f.sigma0 > -rho) {  // cos chi >= sigma0 / rho
    double c = f.sigma0 / rho, s = std::sqrt(1 - c * c), a = std::acos(c);
    keep({{-a, -s, c}, {a, s, c}});
  }
  if (f.sigma1 < rho) {  // cos chi <= sigma1 / rho
    double c = f.sigma1 / rho, s = std::sqrt(1 - c * c), a = std::acos(c);
    keep({{a, s, c}, {2 * kPi - a, -s, c}});
  }
  if (f.eta0 > -rho) {  // sin chi >= eta0 / rho
    double s = f.eta0 / rho, c = std::sqrt(1 - s * s), a = std::asin(s);
    keep({{a, s, c}, {kPi - a, s, -c}});
  }
  if (f.eta1 < rho) {  // sin chi <= eta1 / rho
    double s = f.eta1 / rho, c = std::sqrt(1 - s * s), a = std::asin(s);
    keep({{kPi - a, s, -c}, {2 * kPi + a, s, c}});
  }
  return arcs;
}

// The arcs' ends as signed (+ upper, - lower) sines and cosines of chi.
struct ArcEnds {
  std::array<double, 12> w, s, c;
  int n = 0;
  double chi = 0;  // the arcs' total angle
};

ArcEnds arc_ends(const Arcs& arcs) {
  ArcEnds ends;
  for (int i = 0; i < arcs.n; ++i) {
    const Arc& a = arcs.arc[i];
    ends.chi += a.hi.a - a.lo.a;
    for (auto [t, w] : {std::pair{&a.lo, -1.0}, std::pair{&a.hi, 1.0}}) {
      ends.w[ends.n] = w, ends.c[ends.n] = t->c, ends.s[ends.n] = t->s;
      ++ends.n;
    }
  }
  return ends;
}

// The series' constant factors: c_k = c_(k-1) (2k - 1) / 2k of (1 - x)^(-1/2) = sum c_k x^k,
// 1 / (2k + 1), (2k + 1) / (2k + 2) and 1 / (2k + 2).
struct SeriesTables {
  static constexpr int kTerms = 64;
  std::array<double, kTerms + 3> coef, inverse_odd, ratio, inverse_even;
  SeriesTables() {
    for (int k = 0; k < kTerms + 3; ++k) {
      coef[k] = k == 0 ? 1 : coef[k - 1] * (2 * k - 1) / (2 * k);
      inverse_odd[k] = 1.0 / (2 * k + 1);
      ratio[k] = (2.0 * k + 1) / (2 * k + 2);
      inverse_even[k] = 1.0 / (2 * k + 2);
    }
  }
};
const SeriesTables& series_tables() {
  static const SeriesTables tables;
  return tables;
}

// G / sqrt(r_e / q) = ((q - r_e) - 2 q x) (1 - x)^(-1/2) = sum a_k x^k, and G (r_e cos psi -
// q) / sqrt(r_e / q) = sum d_k x^k, d_k = (r_e - q) a_k - 2 r_e a_(k-1), for a patch's q
// and r_e, with (1 - x)^(-1/2) = sum c_k x^k cut where c_k x_top^k < 1e-6 (1 - x_top):
// the terms beyond sum to under 1e-6 of the first.
struct Series {
  int K = 0;
  std::array<double, SeriesTables::kTerms + 3> a, d;
};

int series_terms(double x_max) {
  const SeriesTables& t = series_tables();
  int K = 0;
  for (double power = 1; K + 1 < SeriesTables::kTerms && t.coef[K] * power > 1e-6 * (1 - x_max);)
    ++K, power *= x_max;
  return K;
}

Series make_series(const CylinderFrame& f) {
  const auto& c = series_tables().coef;
  Series sr;
  sr.K = series_terms(f.x_top);
  for (int k = 0; k <= sr.K + 2; ++k) {
    sr.a[k] = (k <= sr.K ? (f.q - f.r_e) * c[k] : 0) - (k >= 1 && k - 1 <= sr.K ? 2 * f.q * c[k - 1] : 0);
    sr.d[k] = (f.r_e - f.q) * sr.a[k] - (k >= 1 ? 2 * f.r_e * sr.a[k - 1] : 0);
  }
  return sr;
}

// The sums by the series: the integrals of x^k over the arcs, b^k M_k (x = b sin^2 chi,
// b = rho^2 / (4 r_e q)), from M_k = ((2k - 1) M_(k-1) - [sin^(2k-1) chi cos chi]) / 2k,
// and of x^k sigma, rho b^k [sin^(2k+1) chi / (2k + 1)]; stable for b <= 1 (the recurrence
// multiplies rounding errors by under b per order). Up to the order x^(K+2) that x_max =
// min(b, x_top) needs.
ArcSums series_sums(const CylinderFrame& f, const Series& sr, const ArcEnds& ends, double rho) {
  const SeriesTables& t = series_tables();
  const double b = rho * rho / (4 * f.r_e * f.q);
  const int K = std::min(sr.K, series_terms(std::min(b, f.x_top)));
  std::array<double, 12> p, wc, s2;  // per end: w sin^(2k+1) chi, cos chi, sin^2 chi
  for (int e = 0; e < ends.n; ++e)
    p[e] = ends.w[e] * ends.s[e], wc[e] = ends.c[e], s2[e] = ends.s[e] * ends.s[e];
  double M = ends.chi, bk = 1;  // M_k, b^k
  double g = 0, g_sigma = 0, g_u = 0;
  for (int k = 0; k <= K + 2; ++k) {
    double N = 0, B = 0;  // [w sin^(2k+1) chi] and [w sin^(2k+1) chi cos chi]
    for (int e = 0; e < ends.n; ++e) {
      N += p[e];
      B += p[e] * wc[e];
      p[e] *= s2[e];
    }
    g += sr.a[k] * bk * M;
    g_sigma += sr.a[k] * bk * N * t.inverse_odd[k];
    g_u += sr.d[k] * bk * M;
    M = t.ratio[k] * M - t.inverse_even[k] * B;  // M_(k+1) = ((2k + 1) M_k - B) / (2k + 2)
    bk *= b;
  }
  const double g0 = std::sqrt(f.r_e / f.q);
  ArcSums out;
  out.g = g0 * g, out.g_sigma = g0 * rho * g_sigma, out.g_u = g0 * g_u;
  return out;
}

// The same for b > 1: then every arc keeps sin^2 chi < x_top / b < 1/2, so it lies where
// cos chi keeps its sign, and in y = sin chi (dchi = dy / cos chi) the integrand is smooth:
// 8 Gauss-Legendre points in y per arc, with G exact.
ArcSums y_gauss_sums(const CylinderFrame& f, const Arcs& arcs, double rho) {
  ArcSums out;
  const double q = f.q, r_e = f.r_e, g0 = std::sqrt(r_e / q), b = rho * rho / (4 * r_e * q);
  for (int i = 0; i < arcs.n; ++i) {
    const Arc& a = arcs.arc[i];
    const double side = a.lo.c + a.hi.c > 0 ? 1 : -1;  // the sign of cos chi on the arc
    const double mid = 0.5 * (a.hi.s + a.lo.s), half = 0.5 * (a.hi.s - a.lo.s);
    for (int j = 0; j < kArcPoints; ++j) {
      double w = Gauss<kArcPoints>::w[j];
      double y = mid + half * Gauss<kArcPoints>::x[j], cos_chi = side * std::sqrt(1 - y * y);
      double x = b * y * y, G = g0 * (q - r_e - 2 * q * x) / std::sqrt(1 - x);
      double weight = half * w / cos_chi;  // dchi = dy / cos chi
      out.g += weight * G;
      out.g_sigma += weight * G * rho * cos_chi;
      out.g_u += weight * G * (r_e - q - 2 * r_e * x);
    }
  }
  return out;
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

void cylinder_patch_nodes(const CylinderPatch& c, const Vector3d& o, double R_b, double h_max,
                          const std::vector<double>& breaks, std::vector<GapNode>& out) {
  const CylinderFrame f = cylinder_frame(c, o);
  if (!f.facing || f.sigma1 <= f.sigma0 || f.eta1 <= f.eta0) return;
  const double q_in = f.q - f.r_e, h_near = q_in - R_b;  // the gap at the rectangle's origin
  auto gap = [&](double rho) { return h_near + rho * rho / (std::hypot(q_in, rho) + q_in); };
  // The rectangle's nearest and farthest radius, and the radii where its arcs kink: its
  // sides' distances (as for the flat triangle's fans, a side through the origin has none)
  // and its corners.
  const double rho_min = std::hypot(std::clamp(0.0, f.sigma0, f.sigma1), std::clamp(0.0, f.eta0, f.eta1));
  const double h_min = gap(rho_min);
  if (h_min >= h_max) return;  // out of range
  std::vector<double> kinks = breaks;
  const std::array<Vector2d, 4> corner = {Vector2d(f.sigma0, f.eta0), Vector2d(f.sigma1, f.eta0),
                                          Vector2d(f.sigma1, f.eta1), Vector2d(f.sigma0, f.eta1)};
  double rho_max = 0;
  for (int i = 0; i < 4; ++i) {
    const Vector2d &P = corner[i], &Q = corner[(i + 1) % 4];
    double d = std::abs(P.x() * Q.y() - P.y() * Q.x()) / (Q - P).norm();  // the side's line
    if (d > 1e-12 * (P.norm() + Q.norm())) kinks.push_back(gap(d));
    kinks.push_back(gap(P.norm()));
    rho_max = std::max(rho_max, P.norm());
  }
  const double h_top = std::min(gap(rho_max), h_max);
  if (h_top <= h_min) return;
  const Series series = make_series(f);
  gap_integral(h_min, h_top, kinks, [&](double h, double dh) {
    const double r = R_b + h, rho = std::sqrt(std::max(0.0, (h - h_near) * (r + q_in)));
    Arcs arcs = rectangle_arcs(f, rho);
    ArcEnds ends = arc_ends(arcs);
    if (ends.chi <= 0) return;
    const double b = rho * rho / (4 * f.r_e * f.q);
    ArcSums sums = b <= 1 ? series_sums(f, series, ends, rho) : y_gauss_sums(f, arcs, rho);
    // G r_e sin psi = (r_e / q) (q - r_e - 2 q x) eta: [-cos chi] and [cos^3 chi / 3 - cos chi].
    double sin1 = 0, sin3 = 0;
    for (int e = 0; e < ends.n; ++e) {
      double cc = ends.c[e];
      sin1 -= ends.w[e] * cc;
      sin3 += ends.w[e] * (cc * cc * cc / 3 - cc);
    }
    sums.g_v = (f.r_e / f.q) * rho * (q_in * sin1 - 2 * f.q * b * sin3);
    GapNode node;
    node.h_m = h;
    node.scalar_m2 = dh * sums.g;
    node.vector_m2 = (dh / r) * (sums.g_sigma * f.e + sums.g_u * f.u0 + sums.g_v * f.v0);
    out.push_back(node);
  });
}

}  // namespace bubbledem
