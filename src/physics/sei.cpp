#include "bubbledem/physics/sei.hpp"

#include <algorithm>
#include <cmath>

#include "bubbledem/physics/forces.hpp"
#include "bubbledem/physics/plate_laws.hpp"

namespace bubbledem {
namespace {

using Eigen::Vector3d;
using forces::kPi;

struct Local {
  Vector3d p, n;  // body-frame point on the surface and its outward normal
};

// One evaluated point: its parameter on the patch, world position, gap, facing weight
// w = max(0, -n.m), the pressures w P_l of the three laws and the lubrication weight.
struct Point {
  Vector3d q, p, m;
  double h = 0, w = 0, lub = 0;
  std::array<double, 3> wP{};
};

class Integrator {
 public:
  Integrator(const SeiLaws& laws, const Eigen::Matrix3d& R,
             const Vector3d& x, double R_b, double h_min, const SeiSettings& s)
      : laws_(laws), R_(R), x_(x), R_b_(R_b), s_(s) {
    h0_ = std::max(h_min, laws.cutoff_m);
    double reach = s.range_gaps * h0_;
    if (laws.double_layer) reach = std::max(reach, s.range_debye / laws.kappa_1_m);
    out_.h_range_m = h_range_ = h0_ + reach;
    o_body_ = -R.transpose() * x;  // the bubble centre in the body frame
  }

  double h_range() const { return h_range_; }
  const Vector3d& bubble_centre_body() const { return o_body_; }

  Point eval(const Vector3d& q, const Local& l) {
    ++out_.evaluations;
    Point pt;
    pt.q = q;
    pt.p = x_ + R_ * l.p;
    double r = pt.p.norm();
    pt.m = pt.p / r;
    pt.h = r - R_b_;
    pt.w = std::max(0.0, -(R_ * l.n).dot(pt.m));
    if (pt.w > 0) {
      double hs = std::max(pt.h, laws_.cutoff_m);
      if (laws_.van_der_waals) pt.wP[0] = pt.w * plate::van_der_waals_pressure_Pa(laws_.A_J, hs);
      if (laws_.double_layer)
        pt.wP[1] = pt.w * plate::double_layer_pressure_Pa(laws_.eps_r, laws_.kappa_1_m,
                                                          laws_.psi_p_V, laws_.psi_b_V, hs);
      if (laws_.hydrophobic) pt.wP[2] = pt.w * plate::hydrophobic_pressure_Pa(laws_.K_J, hs);
      double ratio = h0_ / hs;
      pt.lub = pt.w * ratio * ratio * ratio;
    }
    return pt;
  }

  // Leaf: the degree-2 rule, centroid weight 3/4, corners 1/12 each.
  void leaf(double area, const Point& a, const Point& b, const Point& c, const Point& g) {
    ++out_.leaves;
    auto add = [&](const Point& pt, double weight) {
      double wa = weight * area;
      for (int l = 0; l < 3; ++l) out_.force[l] += (wa * pt.wP[l]) * pt.m;
      lub_ += wa * pt.lub;
    };
    add(g, 0.75);
    add(a, 1.0 / 12);
    add(b, 1.0 / 12);
    add(c, 1.0 / 12);
  }

  template <class Patch>
  void triangle(const Patch& patch, const Vector3d& q0, const Vector3d& q1, const Vector3d& q2) {
    refine(patch, eval(q0, patch.at(q0)), eval(q1, patch.at(q1)), eval(q2, patch.at(q2)), 0);
  }

  SeiResult finish() {
    Vector3d total = out_.force[0] + out_.force[1] + out_.force[2];
    out_.torque = -x_.cross(total);  // every element force passes through the bubble centre
    double tail = h0_ / h_range_;
    out_.lubrication_radius_m = lub_ / (kPi * h0_ * (1 - tail * tail));
    return out_;
  }

 private:
  template <class Patch>
  void refine(const Patch& patch, const Point& a, const Point& b, const Point& c, int depth) {
    Vector3d qg = patch.centroid(a.q, b.q, c.q);
    Point g = eval(qg, patch.at(qg));
    double reach = std::max({(a.p - g.p).norm(), (b.p - g.p).norm(), (c.p - g.p).norm()});
    if (g.h - reach > h_range_) return;  // the whole triangle is out of range
    double h_lo = std::min({a.h, b.h, c.h, g.h}), h_hi = std::max({a.h, b.h, c.h, g.h});
    if (depth < s_.max_depth &&
        h_hi - h_lo > s_.refine_fraction * std::max(h_lo, laws_.cutoff_m)) {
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

  const SeiLaws& laws_;
  Eigen::Matrix3d R_;
  Vector3d x_, o_body_;
  double R_b_, h0_ = 0, h_range_ = 0;
  SeiSettings s_;
  double lub_ = 0;
  SeiResult out_;
};

// A face triangle: the parameter is the body-frame point itself.
struct FacePatch {
  Vector3d n;
  Local at(const Vector3d& q) const { return {q, n}; }
  Vector3d mid(const Vector3d& a, const Vector3d& b) const { return 0.5 * (a + b); }
  Vector3d centroid(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    return (a + b + c) / 3;
  }
  double area(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    return 0.5 * (b - a).cross(c - a).norm();
  }
};

// An edge cylinder: parameter (t in [0, 1] along the edge, phi in [0, Phi] from n1 to n2).
// Developable: the area is L r_e times the parameter area.
struct EdgePatch {
  Vector3d a, e, n1, b;  // start, edge vector, first normal, unit normal to n1 towards n2
  double r_e, scale;     // scale = L r_e
  Local at(const Vector3d& q) const {
    Vector3d n = std::cos(q.y()) * n1 + std::sin(q.y()) * b;
    return {a + q.x() * e + r_e * n, n};
  }
  Vector3d mid(const Vector3d& p, const Vector3d& q) const { return 0.5 * (p + q); }
  Vector3d centroid(const Vector3d& p, const Vector3d& q, const Vector3d& r) const {
    return (p + q + r) / 3;
  }
  double area(const Vector3d& p, const Vector3d& q, const Vector3d& r) const {
    return 0.5 * scale * std::abs((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x());
  }
};

// A vertex sphere: the parameter is the unit normal; the area is r_e^2 times the solid
// angle (Van Oosterom and Strackee: tan(Omega/2) = |a.(b x c)| / (1 + a.b + b.c + c.a)).
struct VertexPatch {
  Vector3d v;
  double r_e;
  Local at(const Vector3d& u) const { return {v + r_e * u, u}; }
  Vector3d mid(const Vector3d& a, const Vector3d& b) const { return (a + b).normalized(); }
  Vector3d centroid(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    return (a + b + c).normalized();
  }
  double area(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    double omega = 2 * std::atan2(std::abs(a.dot(b.cross(c))), 1 + a.dot(b) + b.dot(c) + c.dot(a));
    return r_e * r_e * omega;
  }
};

void integrate_faces(Integrator& in, const SurfaceGeometry& g, double R_b) {
  const Vector3d& o = in.bubble_centre_body();
  for (const auto& f : g.faces) {
    double side = f.n.dot(f.a - o);  // distance of the bubble centre from the face plane
    if (side >= 0) continue;         // the bubble is behind the face: it does not face it
    // Every point is at least the plane's distance, and the centroid's less the radius, away.
    double far = std::max(-side, (f.centroid - o).norm() - f.radius);
    if (far - R_b > in.h_range()) continue;
    in.triangle(FacePatch{f.n}, f.a, f.b, f.c);
  }
}

// Each edge cylinder is cut into pieces about as long as its arc r_e Phi is wide (but no
// shorter than r_e: a nearly flat edge is a thin strip), so that the four-way subdivision
// keeps its triangles from needless splitting across; pieces out of range are skipped.
void integrate_edges(Integrator& in, const SurfaceGeometry& g, double R_b) {
  const Vector3d& o = in.bubble_centre_body();
  double r_e = g.edge_radius_m;
  for (const auto& e : g.edges) {
    Vector3d ev = e.b - e.a;
    double L = ev.norm();
    double t = std::clamp((o - e.a).dot(ev) / (L * L), 0.0, 1.0);
    if ((e.a + t * ev - o).norm() - r_e - R_b > in.h_range()) continue;
    Vector3d b = (e.n2 - e.n1.dot(e.n2) * e.n1).normalized();
    double phi = std::atan2(e.n2.dot(b), e.n2.dot(e.n1));
    EdgePatch patch{e.a, ev, e.n1, b, r_e, L * r_e};
    int pieces = std::clamp(static_cast<int>(std::ceil(L / (r_e * std::max(phi, 1.0)))), 1, 4096);
    for (int k = 0; k < pieces; ++k) {
      double t0 = double(k) / pieces, t1 = double(k + 1) / pieces;
      Vector3d mid = e.a + 0.5 * (t0 + t1) * ev;
      if ((mid - o).norm() - 0.5 * (t1 - t0) * L - r_e - R_b > in.h_range()) continue;
      in.triangle(patch, {t0, 0, 0}, {t1, 0, 0}, {t1, phi, 0});
      in.triangle(patch, {t0, 0, 0}, {t1, phi, 0}, {t0, phi, 0});
    }
  }
}

void integrate_vertices(Integrator& in, const SurfaceGeometry& g, double R_b) {
  const Vector3d& o = in.bubble_centre_body();
  double r_e = g.edge_radius_m;
  for (const auto& v : g.vertices) {
    if ((v.v - o).norm() - r_e - R_b > in.h_range()) continue;
    VertexPatch patch{v.v, r_e};
    for (size_t i = 0; i < v.cone.size(); ++i)
      in.triangle(patch, v.axis, v.cone[i], v.cone[(i + 1) % v.cone.size()]);
  }
}

}  // namespace

SeiResult integrate_surface(const SurfaceGeometry& g, const SeiLaws& laws,
                            const Eigen::Matrix3d& rotation, const Eigen::Vector3d& x,
                            double bubble_radius_m, double h_min_m, const SeiSettings& settings) {
  Integrator in(laws, rotation, x, bubble_radius_m, h_min_m, settings);
  integrate_faces(in, g, bubble_radius_m);
  if (g.edge_radius_m > 0) {
    integrate_edges(in, g, bubble_radius_m);
    integrate_vertices(in, g, bubble_radius_m);
  }
  return in.finish();
}

}  // namespace bubbledem
