// The radial rules' shared pieces (radial_quadrature.hpp): the arcs of a circle inside a
// signed fan and the gap integral's panel ends.
#include "physics/radial_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bubbledem::radial {

Angle angle_of(const Vector2d& p, const Vector2d& normal, const Vector2d& tangent) {
  double c = p.dot(normal), s = p.dot(tangent), len = std::hypot(c, s);
  return {std::atan2(s, c), s / len, c / len};
}

namespace {

// The fan's part of the circle about the axis: its wedge [lo, hi] (hi - lo < pi, lo in
// (-pi, pi]) less the angles within alpha = arccos(c) of the line's normal (mod 2 pi), with
// c = d / rho on a plane (d the line's distance, rho the circle's radius), tan(delta) cot(psi)
// on a sphere (delta the great circle's angular distance, psi the circle's polar angle).
// `arc(t1, t2)` gets each arc's ends in the fan's frame (angles from its line's normal).
template <class Arc>
void for_each_arc(const Fan& f, double c, Arc arc) {
  Angle minus{0, 0, 1}, plus{0, 0, 1}, wrap{2 * std::numbers::pi, 0, 1};  // -alpha, alpha and 2 pi - alpha
  if (c < 1) {
    c = std::max(c, -1.0);
    double s = std::sqrt(std::max(0.0, 1 - c * c)), alpha = std::acos(c);
    minus = {-alpha, -s, c};
    plus = {alpha, s, c};
    wrap = {2 * std::numbers::pi - alpha, -s, c};
  }
  auto clipped = [&](const Angle& t1, const Angle& t2) {
    if (t2.a > t1.a) arc(t1, t2);
  };
  clipped(f.lo, f.hi.a < minus.a ? f.hi : minus);
  clipped(f.lo.a > plus.a ? f.lo : plus, f.hi.a < wrap.a ? f.hi : wrap);
}

}  // namespace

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

}  // namespace bubbledem::radial
