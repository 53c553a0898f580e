// Adaptive subdivision of the hull's patches (sei_patches.hpp) into the integrator's leaves:
// triangles split at their smallest gap and then in four, edge cylinders' parameter
// rectangles halved across the direction in which their gap varies most.
#include <algorithm>
#include <array>
#include <cmath>

#include "physics/sei_integrator.hpp"
#include "physics/sei_patches.hpp"

namespace bubbledem::sei {

// A triangle of parameters q0, q1, q2 whose smallest gap is at `low`: one leaf if its gap
// (with the smallest) varies within the tolerance, else split at `low` into the (up to)
// three triangles that have it as a corner: every leaf then samples the gap's minimum where
// it lies in it, and the refinement cannot step over a dip between its sample points.
template <class Patch>
void Integrator::triangle(const Patch& patch, const Vector3d& q0, const Vector3d& q1,
                          const Vector3d& q2, const Vector3d& low) {
  Point a = eval(q0, patch.at(q0)), b = eval(q1, patch.at(q1)), c = eval(q2, patch.at(q2));
  double h_low = (x_ + R_ * patch.at(low).p).norm() - R_b_;
  Vector3d qg = patch.centroid(q0, q1, q2);
  Point g = eval(qg, patch.at(qg));
  double reach = std::max({(a.p - g.p).norm(), (b.p - g.p).norm(), (c.p - g.p).norm()});
  if (g.h - reach > h_range_) return;  // the whole triangle is out of range
  double h_lo = std::max(std::min({a.h, b.h, c.h, g.h, h_low}), laws_.cutoff_m),
         h_hi = std::max(std::max({a.h, b.h, c.h, g.h}), laws_.cutoff_m);
  if (h_hi - h_lo <= tolerance(h_lo)) {
    leaf(patch.area(q0, q1, q2), a, b, c, g);
    return;
  }
  Point m = eval(low, patch.at(low));
  double whole = (q1 - q0).cross(q2 - q0).norm();
  auto part = [&](const Point& u, const Point& v, const Point& w) {
    if ((v.q - u.q).cross(w.q - u.q).norm() > 1e-9 * whole) refine(patch, u, v, w, 0);
  };
  part(m, b, c);
  part(a, m, c);
  part(a, b, m);
}

// Split at the parameter (t_low, f_low) of the smallest gap where it lies inside, as for
// triangles.
template <class Patch>
void Integrator::rectangle(const Patch& patch, double t0, double t1, double f0, double f1,
                           double t_low, double f_low) {
  auto at = [&](double t, double f) {
    Vector3d q(t, f, 0);
    return eval(q, patch.at(q));
  };
  double ts[3] = {t0, t1, t1}, fs[3] = {f0, f1, f1};
  int nt = 1, nf = 1;
  if (t_low > t0 && t_low < t1) ts[nt++] = t_low;
  if (f_low > f0 && f_low < f1) fs[nf++] = f_low;
  ts[nt] = t1;
  fs[nf] = f1;
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < nf; ++j)
      refine_rectangle(patch, {at(ts[i], fs[j]), at(ts[i + 1], fs[j]), at(ts[i], fs[j + 1]),
                               at(ts[i + 1], fs[j + 1])}, 0);
}

template <class Patch>
void Integrator::refine(const Patch& patch, const Point& a, const Point& b, const Point& c,
                        int depth) {
  Vector3d qg = patch.centroid(a.q, b.q, c.q);
  Point g = eval(qg, patch.at(qg));
  double reach = std::max({(a.p - g.p).norm(), (b.p - g.p).norm(), (c.p - g.p).norm()});
  if (g.h - reach > h_range_) return;  // the whole triangle is out of range
  // Gaps below the cut-off all feel the cut-off's pressure: their variation does not count.
  double c_ = laws_.cutoff_m;
  double h_lo = std::max(std::min({a.h, b.h, c.h, g.h}), c_),
         h_hi = std::max(std::max({a.h, b.h, c.h, g.h}), c_);
  if (depth < s_.max_depth && h_hi - h_lo > tolerance(h_lo)) {
    Vector3d qab = patch.mid(a.q, b.q), qbc = patch.mid(b.q, c.q), qca = patch.mid(c.q, a.q);
    Point ab = eval(qab, patch.at(qab)), bc = eval(qbc, patch.at(qbc)),
          ca = eval(qca, patch.at(qca));
    refine(patch, a, ab, ca, depth + 1);
    refine(patch, ab, b, bc, depth + 1);
    refine(patch, ca, bc, c, depth + 1);
    refine(patch, ab, bc, ca, depth + 1);
    return;
  }
  leaf(patch.area(a.q, b.q, c.q), a, b, c, g);
}

// Corners (t0, f0), (t1, f0), (t0, f1), (t1, f1). The gap across an edge cylinder varies
// on the scale sqrt(2 r_e h), along it on sqrt(2 R_b h) or faster where the edge slopes
// away: the rectangle is halved across the direction in which its gap varies most (both
// when the variation is inside), so its leaves take the gap's own aspect ratio. A leaf uses
// the degree-3 rule centre 2/3, corners 1/12 each.
template <class Patch>
void Integrator::refine_rectangle(const Patch& patch, const std::array<Point, 4>& c, int depth) {
  Vector3d qg = 0.5 * (c[0].q + c[3].q);
  Point g = eval(qg, patch.at(qg));
  double reach = 0, h_lo = g.h, h_hi = g.h;
  for (const Point& pt : c) {
    reach = std::max(reach, (pt.p - g.p).norm());
    h_lo = std::min(h_lo, pt.h);
    h_hi = std::max(h_hi, pt.h);
  }
  h_lo = std::max(h_lo, laws_.cutoff_m), h_hi = std::max(h_hi, laws_.cutoff_m);  // as for triangles
  if (g.h - reach > h_range_) return;  // the whole rectangle is out of range
  if (depth < 2 * s_.max_depth && h_hi - h_lo > tolerance(h_lo)) {
    double along = std::max(std::abs(c[1].h - c[0].h), std::abs(c[3].h - c[2].h));
    double across = std::max(std::abs(c[2].h - c[0].h), std::abs(c[3].h - c[1].h));
    bool inside = std::max(along, across) < 0.5 * (h_hi - h_lo);
    split_rectangle(patch, c, depth, inside || along >= across, inside || across > along);
    return;
  }
  ++out_.leaves;
  double area = patch.area(c[0].q, c[3].q);
  add(g, area * 2 / 3);
  for (const Point& pt : c) add(pt, area / 12);
}

template <class Patch>
void Integrator::split_rectangle(const Patch& patch, const std::array<Point, 4>& c, int depth,
                                 bool in_t, bool in_phi) {
  auto at = [&](const Vector3d& q) { return eval(q, patch.at(q)); };
  if (in_t && in_phi) {
    Point b = at(0.5 * (c[0].q + c[1].q)), t = at(0.5 * (c[2].q + c[3].q)),
          l = at(0.5 * (c[0].q + c[2].q)), r = at(0.5 * (c[1].q + c[3].q)),
          m = at(0.5 * (c[0].q + c[3].q));
    refine_rectangle(patch, {c[0], b, l, m}, depth + 2);
    refine_rectangle(patch, {b, c[1], m, r}, depth + 2);
    refine_rectangle(patch, {l, m, c[2], t}, depth + 2);
    refine_rectangle(patch, {m, r, t, c[3]}, depth + 2);
  } else if (in_t) {
    Point b = at(0.5 * (c[0].q + c[1].q)), t = at(0.5 * (c[2].q + c[3].q));
    refine_rectangle(patch, {c[0], b, c[2], t}, depth + 1);
    refine_rectangle(patch, {b, c[1], t, c[3]}, depth + 1);
  } else {
    Point l = at(0.5 * (c[0].q + c[2].q)), r = at(0.5 * (c[1].q + c[3].q));
    refine_rectangle(patch, {c[0], c[1], l, r}, depth + 1);
    refine_rectangle(patch, {l, r, c[2], c[3]}, depth + 1);
  }
}

// The patches the hull's traversal subdivides (sei.cpp, sei_edges.cpp).
template void Integrator::triangle<FacePatch>(const FacePatch&, const Vector3d&, const Vector3d&,
                                              const Vector3d&, const Vector3d&);
template void Integrator::triangle<VertexPatch>(const VertexPatch&, const Vector3d&,
                                                const Vector3d&, const Vector3d&, const Vector3d&);
template void Integrator::rectangle<EdgePatch>(const EdgePatch&, double, double, double, double,
                                               double, double);

}  // namespace bubbledem::sei
