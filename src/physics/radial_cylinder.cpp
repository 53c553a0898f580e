// The cylinder patch's radial rule (radial_rule.hpp), a rounded edge: its frame about the
// bubble centre, the arcs of each circle of the plane (sigma, eta) inside its rectangle, and
// its nodes. The angular sums over the arcs are in radial_cylinder_series.cpp.
#include "physics/radial_rule.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>
#include <numbers>

#include "physics/radial_cylinder.hpp"

namespace bubbledem {

using namespace radial;  // the rules' shared pieces (radial_quadrature.hpp, radial_cylinder.hpp)

namespace {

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
  for (double shift : {0.0, -2 * std::numbers::pi, 2 * std::numbers::pi}) {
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

Angle shifted(Angle t, double by) {
  t.a += by;
  return t;
}

// The arcs of `in` within y (its turns by -2 pi, 0, 2 pi).
void intersect(const Arcs& in, const Arc& y, Arcs& out) {
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const Arc& x = in.arc[i];
    for (double shift : {-2 * std::numbers::pi, 0.0, 2 * std::numbers::pi}) {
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
  arcs.arc[arcs.n++] = {{0, 0, 1}, {2 * std::numbers::pi, 0, 1}};  // the whole circle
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
    keep({{a, s, c}, {2 * std::numbers::pi - a, -s, c}});
  }
  if (f.eta0 > -rho) {  // sin chi >= eta0 / rho
    double s = f.eta0 / rho, c = std::sqrt(1 - s * s), a = std::asin(s);
    keep({{a, s, c}, {std::numbers::pi - a, s, -c}});
  }
  if (f.eta1 < rho) {  // sin chi <= eta1 / rho
    double s = f.eta1 / rho, c = std::sqrt(1 - s * s), a = std::asin(s);
    keep({{std::numbers::pi - a, s, -c}, {2 * std::numbers::pi + a, s, c}});
  }
  return arcs;
}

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

}  // namespace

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
