#pragma once
// Internal to surface element integration (sei.hpp): the integrator, which evaluates the
// kernels at points of the rounded hull and sums them, over the radial rules' nodes
// (sei_integrator.cpp) or adaptive subdivision's leaves (sei_subdivision.cpp), and collects
// the squeeze film's nodes.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "physics/plate_laws.hpp"
#include "physics/radial_rule.hpp"
#include "physics/sei.hpp"
#include "physics/squeeze_film.hpp"
#include "physics/surface_geometry.hpp"

namespace bubbledem::sei {

using Eigen::Vector3d;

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

// The sums over the facing surface at one pose, patch by patch; finish() turns them into
// the result.
class Integrator {
 public:
  // For the pose (rotation R body -> world, centre of mass x) whose smallest gap is h_min:
  // the kernels' and the film's ranges.
  Integrator(const SeiLaws& laws, const Eigen::Matrix3d& R, const Vector3d& x, double R_b,
             double h_min, const SeiSettings& s);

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

  double force_range() const { return std::max(h_cube_, h_edl_); }  // of the surface forces

  // The patches of `tree` whose boxes come within the force range of the bubble (its centre's
  // distance R_b + h_range, with a margin for rounding), ascending: every patch a scan would
  // not skip as out of range, in the scan's order (valid until the next call).
  const std::vector<int>& near_patches(const geometry::AabbTree& tree, double R_b) {
    tree.within(o_body_, (R_b + h_range_) * (1 + 1e-9), patches_);
    return patches_;
  }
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

  // Adaptive subdivision (sei_subdivision.cpp) of the patches of sei_patches.hpp: a triangle
  // about its smallest gap at `low`, an edge cylinder's parameter rectangle about its
  // smallest gap at (t_low, f_low).
  template <class Patch>
  void triangle(const Patch& patch, const Vector3d& q0, const Vector3d& q1, const Vector3d& q2,
                const Vector3d& low);
  template <class Patch>
  void rectangle(const Patch& patch, double t0, double t1, double f0, double f1, double t_low,
                 double f_low);

  // The radial rules (radial_rule.hpp) on a face triangle, an edge cylinder and a vertex
  // sphere, their nodes into the sums (sei_integrator.cpp).
  template <class Patch>
  void face(const Patch& patch, const FlatTriangle& t, double h_low);
  void cylinder_patch(const CylinderPatch& c);
  bool sphere_patch(const SpherePatch& s);
  void add_nodes();

  // The forces, the torque and the lubrication radius from the sums (sei_integrator.cpp).
  SeiResult finish();

 private:
  template <class Patch>
  void refine(const Patch& patch, const Point& a, const Point& b, const Point& c, int depth);
  template <class Patch>
  void refine_rectangle(const Patch& patch, const std::array<Point, 4>& c, int depth);
  template <class Patch>
  void split_rectangle(const Patch& patch, const std::array<Point, 4>& c, int depth, bool in_t,
                       bool in_phi);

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
  std::vector<int> patches_;
  SeiResult out_;
};

// The hull's edge cylinders into the integrator (sei_edges.cpp).
void integrate_edges(Integrator& in, const SurfaceGeometry& g, double R_b,
                     SeiSettings::Rule rule);

}  // namespace bubbledem::sei
