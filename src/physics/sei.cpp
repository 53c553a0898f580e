#include "bubbledem/physics/sei.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bubbledem/geometry/closest_point.hpp"
#include "bubbledem/physics/radial_rule.hpp"
#include "bubbledem/physics/forces.hpp"
#include "bubbledem/physics/plate_laws.hpp"
#include "bubbledem/physics/squeeze_film.hpp"

namespace bubbledem {
namespace {

using Eigen::Vector3d;
using forces::kPi;
using geometry::closest_on_triangle;

struct Local {
  Vector3d p, n;       // body-frame point on the surface and its outward normal
  double density = 1;  // area per parameter area, relative to the patch's area() scale
};

// One evaluated point: its parameter on the patch, world position, gap and facing weight
// w = max(0, -n.m), and the kernels the laws share: w / h_s^3 (van der Waals, hydrophobic
// and the lubrication weight are multiples of it) and w times the double layer's two
// pressure terms (psi_p psi_b and psi_p^2 + psi_b^2).
struct Point {
  Vector3d q, p, m;
  double h = 0, w = 0, k3 = 0, kEc = 0, kEs = 0;  // kEc, kEs: w times the EDL's two pressure terms
};
class Integrator {
 public:
  Integrator(const SeiLaws& laws, const Eigen::Matrix3d& R,
             const Vector3d& x, double R_b, double h_min, const SeiSettings& s)
      : laws_(laws), R_(R), x_(x), R_b_(R_b), s_(s),
        edl_(laws.eps_r, laws.kappa_1_m, laws.psi_p_V, laws.psi_b_V) {
    h0_ = std::max(h_min, laws.cutoff_m);
    h_cube_ = h0_ + s.range_gaps * h0_;
    h_edl_ = laws.double_layer ? h0_ + s.range_debye / laws.kappa_1_m : 0;
    h_film_ = s.film_range_m > 0 ? h0_ + s.film_range_m : 0;
    split_ = s.film_split_m > 0 ? s.film_split_m : h_film_;
    double reach = s.film_near_only ? std::min(h_film_, split_) : h_film_;
    out_.h_range_m = h_range_ = std::max({h_cube_, h_edl_, reach});
    out_.h_film_m = h_film_;
    out_.h0_m = h0_;
    o_body_ = -R.transpose() * x;  // the bubble centre in the body frame
    breaks_ = {laws.cutoff_m, h_cube_};  // where the kernels kink or end (the radial rules)
    if (h_edl_ > 0) breaks_.push_back(h_edl_);
  }

  // A film node within the film's reach: near (below the split) or far.
  void film_node(const FilmNode& nd) {
    if (nd.h_m >= h_film_) return;
    if (nd.h_m < split_)
      out_.film.push_back(nd);
    else if (!s_.film_near_only)
      out_.film_far.push_back(nd);
  }

  // The squeeze-film factor of the patches that follow (squeeze_film.hpp): 1 for faces and
  // vertex spheres, the elliptic contact's for edge cylinders.
  void set_anisotropy(double s) { anisotropy_ = s; }

  double h_range() const { return h_range_; }
  double cutoff() const { return laws_.cutoff_m; }
  const Vector3d& bubble_centre_body() const { return o_body_; }

  Point eval(const Vector3d& q, const Local& l) {
    ++out_.evaluations;
    Point pt;
    pt.q = q;
    pt.p = x_ + R_ * l.p;
    double r = pt.p.norm();
    pt.m = pt.p / r;
    pt.h = r - R_b_;
    double w = -(R_ * l.n).dot(pt.m) * l.density;
    pt.w = w;
    if (w > 0) {  // each kernel within its own range
      double hs = std::max(pt.h, laws_.cutoff_m);
      if (hs < h_cube_) pt.k3 = w / (hs * hs * hs);
      if (hs < h_edl_) {
        auto [cross, squares] = edl_.pressure_terms_Pa(hs);
        pt.kEc = w * cross, pt.kEs = w * squares;
      }
    }
    return pt;
  }

  // A leaf: sum_i weight_i area (kernels at point i).
  void add(const Point& pt, double weighted_area) {
    s3_ += (weighted_area * pt.k3) * pt.m;
    sEc_ += (weighted_area * pt.kEc) * pt.m;
    sEs_ += (weighted_area * pt.kEs) * pt.m;
    if (pt.w > 0) {
      double area = weighted_area * pt.w;
      film_node({pt.h, area, area * pt.m, anisotropy_});
    }
  }
  // Triangle leaf: the degree-2 rule, centroid weight 3/4, corners 1/12 each.
  void leaf(double area, const Point& a, const Point& b, const Point& c, const Point& g) {
    ++out_.leaves;
    add(g, 0.75 * area);
    for (const Point* pt : {&a, &b, &c}) add(*pt, area / 12);
  }

  // A triangle of parameters q0, q1, q2 whose smallest gap is at `low`: one leaf if its gap
  // (with the smallest) varies within the tolerance, else split at `low` into the (up to)
  // three triangles that have it as a corner: every leaf then samples the gap's minimum where
  // it lies in it, and the refinement cannot step over a dip between its sample points.
  template <class Patch>
  void triangle(const Patch& patch, const Vector3d& q0, const Vector3d& q1, const Vector3d& q2,
                const Vector3d& low) {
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
  void rectangle(const Patch& patch, double t0, double t1, double f0, double f1, double t_low,
                 double f_low) {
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

  // A face triangle (body frame) whose smallest gap, at its point closest to the bubble
  // centre, is h_low: one leaf if its gap varies within the tolerance (the largest is at a
  // corner), else the exact rule about the perpendicular's foot.
  template <class Patch>
  void face(const Patch& patch, const FlatTriangle& t, double h_low) {
    Point a = eval(t.a, patch.at(t.a)), b = eval(t.b, patch.at(t.b)), c = eval(t.c, patch.at(t.c));
    double h_lo = std::max(h_low, laws_.cutoff_m), h_hi = std::max({a.h, b.h, c.h, laws_.cutoff_m});
    if (h_hi - h_lo <= tolerance(h_lo)) {
      Vector3d qg = patch.centroid(t.a, t.b, t.c);
      leaf(patch.area(t.a, t.b, t.c), a, b, c, eval(qg, patch.at(qg)));
      return;
    }
    nodes_.clear();
    flat_triangle_nodes(t, o_body_, R_b_, h_low, h_range_, breaks_, nodes_);
    add_nodes();
  }

  // An edge cylinder by the same rule.
  void cylinder_patch(const CylinderPatch& c) {
    nodes_.clear();
    cylinder_patch_nodes(c, o_body_, R_b_, h_range_, breaks_, nodes_);
    add_nodes();
  }

  // A vertex sphere by the same rule; false if it must be subdivided instead.
  bool sphere_patch(const SpherePatch& s) {
    nodes_.clear();
    if (!sphere_patch_nodes(s, o_body_, R_b_, h_range_, breaks_, nodes_)) return false;
    add_nodes();
    return true;
  }

  // The rule's nodes (body frame) into the faces' sums.
  void add_nodes() {
    ++out_.leaves;
    out_.evaluations += static_cast<long>(nodes_.size());
    for (const GapNode& nd : nodes_) {
      double hs = std::max(nd.h_m, laws_.cutoff_m);
      film_node({nd.h_m, nd.scalar_m2, R_ * nd.vector_m2, anisotropy_});
      if (hs < h_cube_) face_s3_ += nd.vector_m2 / (hs * hs * hs);
      if (hs < h_edl_) {
        auto [cross, squares] = edl_.pressure_terms_Pa(hs);
        face_sEc_ += cross * nd.vector_m2;
        face_sEs_ += squares * nd.vector_m2;
      }
    }
  }

  SeiResult finish() {
    s3_ += R_ * face_s3_;  // the rules' sums are in the body frame
    sEc_ += R_ * face_sEc_;
    sEs_ += R_ * face_sEs_;
    // van der Waals and hydrophobic pressures are -A/(6 pi h^3) and -K/(6 pi h^3); their sum
    // and the lubrication weight get a paraboloidal gap's tail beyond h_cube (sei.hpp).
    double tail = h0_ / h_cube_, restore = 1 / (1 - tail * tail);
    if (laws_.van_der_waals) out_.force[0] = (-restore * laws_.A_J / (6 * kPi)) * s3_;
    out_.double_layer_terms = {sEc_, sEs_};
    out_.force[1] = sEc_ + sEs_;
    if (laws_.hydrophobic) out_.force[2] = (-restore * laws_.K_J / (6 * kPi)) * s3_;
    Vector3d total = out_.force[0] + out_.force[1] + out_.force[2];
    out_.torque = -x_.cross(total);  // every element force passes through the bubble centre
    if (h_film_ > 0) {
      SqueezeFilmInput film{h0_, h_film_, laws_.cutoff_m};
      out_.lubrication_radius_m = squeeze_film({{&out_.film}, {&out_.film_far}}, film).radius_m;
    }
    return out_;
  }

 private:
  // The largest gap variation a leaf may span: refine_fraction of its gap near h0, more
  // farther out, where a leaf carries less of the force. A leaf at gap h carries a share
  // ~ (h0/h)^2 of the 1/h^3 pressures (over an area growing ~ h) and ~ h0/h of the double
  // layer's ~ 1/h^2 pressure inside the Debye length (less beyond it), so a relative error
  // growing as h/h0, resp. sqrt(h/h0), keeps the sum bounded: the tolerance grows as the
  // square root of that, (h/h0)^(1/2) without the double layer, (h/h0)^(1/4) with it.
  double tolerance(double h_lo) const {
    double h = std::max(h_lo, laws_.cutoff_m), ratio = std::max(h / h0_, 1.0);
    return s_.refine_fraction * h * (h < h_edl_ ? std::sqrt(std::sqrt(ratio)) : std::sqrt(ratio));
  }

  template <class Patch>
  void refine(const Patch& patch, const Point& a, const Point& b, const Point& c, int depth) {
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
  void refine_rectangle(const Patch& patch, const std::array<Point, 4>& c, int depth) {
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
  void split_rectangle(const Patch& patch, const std::array<Point, 4>& c, int depth, bool in_t,
                       bool in_phi) {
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

  const SeiLaws& laws_;
  Eigen::Matrix3d R_;
  Vector3d x_, o_body_;
  double R_b_, h0_ = 0, h_range_ = 0;
  double h_cube_ = 0, h_edl_ = 0;  // the ranges of the 1/h^3 kernel and of the double layer
  double h_film_ = 0;              // the squeeze film's nodes reach this gap (0: none)
  double split_ = 0;               // ... those from this gap on are the far ones
  double anisotropy_ = 1;
  SeiSettings s_;
  plate::DoubleLayer edl_;
  Vector3d s3_ = Vector3d::Zero(), sEc_ = Vector3d::Zero(), sEs_ = Vector3d::Zero();
  Vector3d face_s3_ = Vector3d::Zero(), face_sEc_ = Vector3d::Zero(), face_sEs_ = Vector3d::Zero();
  std::vector<GapNode> nodes_;
  std::vector<double> breaks_;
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
// Developable: the area is L r_e dt dphi.
// The angle enters through tau = tan(phi / 2) (phi < pi on a convex hull), whose normal
// ((1 - tau^2) n1 + 2 tau b) / (1 + tau^2) needs no trigonometry; dphi = 2 dtau / (1 + tau^2)
// is each point's density.
struct EdgePatch {
  Vector3d a, e, n1, b;  // start, edge vector, first normal, unit normal to n1 towards n2
  double r_e, scale;     // scale = L r_e
  static double tau(double phi) { return std::tan(0.5 * phi); }
  Local at(const Vector3d& q) const {
    double t2 = q.y() * q.y(), d = 1 / (1 + t2);
    Vector3d n = ((1 - t2) * d) * n1 + (2 * q.y() * d) * b;
    return {a + q.x() * e + r_e * n, n, 2 * d};
  }
  Vector3d mid(const Vector3d& p, const Vector3d& q) const { return 0.5 * (p + q); }
  Vector3d centroid(const Vector3d& p, const Vector3d& q, const Vector3d& r) const {
    return (p + q + r) / 3;
  }
  double area(const Vector3d& lo, const Vector3d& hi) const {  // of a parameter rectangle
    return scale * std::abs((hi - lo).x() * (hi - lo).y());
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

void integrate_faces(Integrator& in, const SurfaceGeometry& g, double R_b,
                     SeiSettings::Rule rule) {
  const Vector3d& o = in.bubble_centre_body();
  in.set_anisotropy(1);
  for (const auto& f : g.faces) {
    double side = f.n.dot(f.a - o);  // distance of the bubble centre from the face plane
    if (side >= 0) continue;         // the bubble is behind the face: it does not face it
    // Every point is at least the plane's distance, and the centroid's less the radius, away.
    double far = std::max(-side, (f.centroid - o).norm() - f.radius);
    if (far - R_b > in.h_range()) continue;
    Vector3d low = closest_on_triangle(o, f.a, f.b, f.c);
    if (rule == SeiSettings::Rule::subdivide)
      in.triangle(FacePatch{f.n}, f.a, f.b, f.c, low);
    else
      in.face(FacePatch{f.n}, {f.a, f.b, f.c, f.n}, (low - o).norm() - R_b);
  }
}

// The part of an edge cylinder within the force range, |p - o| <= R_b + h_range =: R_r. With
// s the axial distance from the foot of o on the axis, q the axis's distance from o and psi
// the angle between the normal and the direction from the axis towards o,
// |p - o|^2 = s^2 + q^2 + r_e^2 - 2 r_e q cos psi, so only |s| <= sqrt(R_r^2 - (q - r_e)^2)
// and cos psi >= (q^2 + r_e^2 - R_r^2) / (2 r_e q) can be in range.
struct EdgeWindow {
  double t0 = 0, t1 = 0, f0 = 0, f1 = 0;  // parameter ranges (along, around)
  double f_dir = 0;                       // the around-parameter of the direction towards o
  bool empty = true;
};

EdgeWindow edge_window(const Vector3d& o, const Vector3d& a, const Vector3d& ev, const Vector3d& n1,
                       const Vector3d& b, double phi, double r_e, double reach) {
  EdgeWindow w;
  double L2 = ev.squaredNorm(), t_foot = (o - a).dot(ev) / L2;
  Vector3d to_o = o - (a + t_foot * ev);  // perpendicular to the axis
  double q = to_o.norm();
  double s2 = reach * reach - (q - r_e) * (q - r_e);
  if (s2 <= 0) return w;
  double dt = std::sqrt(s2 / L2);
  w.t0 = std::max(0.0, t_foot - dt), w.t1 = std::min(1.0, t_foot + dt);
  w.f_dir = std::atan2(to_o.dot(b), to_o.dot(n1));
  double c = (q * q + r_e * r_e - reach * reach) / (2 * r_e * q);
  if (c > 1 || w.t1 <= w.t0) return w;
  double psi = c <= -1 ? forces::kPi : std::acos(c);
  w.f0 = phi, w.f1 = 0;  // the hull of [f_dir - psi, f_dir + psi] (mod 2 pi) within [0, phi]
  for (double shift : {-2 * forces::kPi, 0.0, 2 * forces::kPi}) {
    double lo = std::max(0.0, w.f_dir + shift - psi), hi = std::min(phi, w.f_dir + shift + psi);
    if (hi > lo) w.f0 = std::min(w.f0, lo), w.f1 = std::max(w.f1, hi);
  }
  w.empty = w.f1 <= w.f0;
  return w;
}

// The squeeze-film factor of an edge cylinder (squeeze_film.hpp) of radius r_e whose axis
// lies at q from the bubble centre o, its foot on the edge: its gap is elliptic, R_x = r_e (q -
// r_e) / q across, R_y = q - r_e along, where the film lies on it, i.e. where the direction to
// o lies inside its normals' range by more than the film's half-width across,
// psi_f = sqrt(2 h / r_e) (h its smallest gap); at the range's ends the film spreads onto the
// faces: the factor goes linearly to 1 there (a face's rim, a flat-turning edge).
double edge_anisotropy(const SurfaceGeometry::Edge& e, const Vector3d& foot, const Vector3d& o,
                       double r_e, double R_b, double cutoff) {
  Vector3d to_o = o - foot;
  double q = to_o.norm(), q_in = std::max(q - r_e, r_e);
  double psi = std::atan2(to_o.dot(e.turn), to_o.dot(e.n1));
  double inside = std::min(psi, e.angle - psi);
  if (inside <= 0) return 1;
  double psi_f = std::sqrt(2 * std::max(q_in - R_b, cutoff) / r_e);
  double on = std::min(1.0, inside / psi_f);
  return 1 - on * (1 - elliptic_factor(r_e * q_in / q, q_in));
}

// Each edge's window is cut into pieces about 8 times as long as its arc r_e Phi is wide
// (Phi taken as at least 1 rad), so that pieces far out of range are skipped whole; the
// rectangles' directional splitting does the rest.
void integrate_edges(Integrator& in, const SurfaceGeometry& g, double R_b,
                     SeiSettings::Rule rule) {
  const Vector3d& o = in.bubble_centre_body();
  double r_e = g.edge_radius_m;
  for (const auto& e : g.edges) {
    Vector3d ev = e.b - e.a;
    double L = ev.norm();
    const Vector3d& b = e.turn;
    const double phi = e.angle;
    double t_foot = (o - e.a).dot(ev) / (L * L);
    bool foot_on_edge = t_foot >= 0 && t_foot <= 1;
    in.set_anisotropy(foot_on_edge ? edge_anisotropy(e, e.a + t_foot * ev, o, r_e, R_b, in.cutoff()) : 1);
    if (rule == SeiSettings::Rule::radial && foot_on_edge) {
      if ((e.a + t_foot * ev - o).norm() - r_e - R_b <= in.h_range())
        in.cylinder_patch({e.a, ev / L, e.n1, b, L, r_e, phi});
      continue;
    }
    EdgeWindow w = edge_window(o, e.a, ev, e.n1, b, phi, r_e, R_b + in.h_range());
    if (w.empty) continue;
    EdgePatch patch{e.a, ev, e.n1, b, r_e, L * r_e};
    // The smallest gap: at the axis point nearest the bubble centre, facing it.
    double t = std::clamp((o - e.a).dot(ev) / (L * L), 0.0, 1.0);
    double f_low = std::clamp(w.f_dir, 0.0, phi);
    double span = (w.t1 - w.t0) * L;
    int pieces = std::clamp(static_cast<int>(std::ceil(span / (8 * r_e * std::max(phi, 1.0)))), 1, 4096);
    for (int k = 0; k < pieces; ++k) {
      double t0 = w.t0 + (w.t1 - w.t0) * k / pieces, t1 = w.t0 + (w.t1 - w.t0) * (k + 1) / pieces;
      Vector3d mid = e.a + 0.5 * (t0 + t1) * ev;
      if ((mid - o).norm() - 0.5 * (t1 - t0) * L - r_e - R_b > in.h_range()) continue;
      in.rectangle(patch, t0, t1, EdgePatch::tau(w.f0), EdgePatch::tau(w.f1), t,
                   EdgePatch::tau(f_low));
    }
  }
}

void integrate_vertices(Integrator& in, const SurfaceGeometry& g, double R_b,
                        SeiSettings::Rule rule) {
  const Vector3d& o = in.bubble_centre_body();
  double r_e = g.edge_radius_m;
  in.set_anisotropy(1);
  for (const auto& v : g.vertices) {
    if ((v.v - o).norm() - r_e - R_b > in.h_range()) continue;
    if (rule == SeiSettings::Rule::radial && in.sphere_patch({v.v, r_e, v.cone})) continue;
    VertexPatch patch{v.v, r_e};
    Vector3d towards = (o - v.v).normalized();  // the sphere's point nearest the bubble centre
    for (size_t i = 0; i < v.cone.size(); ++i) {
      const Vector3d &c1 = v.cone[i], &c2 = v.cone[(i + 1) % v.cone.size()];
      // Its nearest point on the fan triangle (on the unit sphere: closest chord point, normalised).
      Vector3d low = closest_on_triangle(towards, v.axis, c1, c2).normalized();
      in.triangle(patch, v.axis, c1, c2, low);
    }
  }
}

}  // namespace

double rounded_hull_gap(const SurfaceGeometry& g, const Eigen::Matrix3d& rotation,
                        const Eigen::Vector3d& x, double bubble_radius_m) {
  // The rounded hull is the union of the offset face prisms, the edge capsules and the
  // vertex balls: its distance from the bubble centre is the least of theirs.
  const Vector3d o = -rotation.transpose() * x;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& f : g.faces) d = std::min(d, (closest_on_triangle(o, f.a, f.b, f.c) - o).norm());
  double r_e = g.edge_radius_m;
  for (const auto& e : g.edges) {
    Vector3d ev = e.b - e.a;
    double t = std::clamp((o - e.a).dot(ev) / ev.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (e.a + t * ev - o).norm() - r_e);
  }
  for (const auto& v : g.vertices) d = std::min(d, (v.v - o).norm() - r_e);
  return d - bubble_radius_m;
}

SeiResult integrate_surface(const SurfaceGeometry& g, const SeiLaws& laws,
                            const Eigen::Matrix3d& rotation, const Eigen::Vector3d& x,
                            double bubble_radius_m, const SeiSettings& settings) {
  double h_min_m = rounded_hull_gap(g, rotation, x, bubble_radius_m);
  Integrator in(laws, rotation, x, bubble_radius_m, h_min_m, settings);
  integrate_faces(in, g, bubble_radius_m, settings.faces);
  if (g.edge_radius_m > 0) {
    integrate_edges(in, g, bubble_radius_m, settings.edges);
    integrate_vertices(in, g, bubble_radius_m, settings.vertices);
  }
  return in.finish();
}

}  // namespace bubbledem
