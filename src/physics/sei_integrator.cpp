// The integrator's set-up, the radial rules' nodes into its sums, and its result: the
// forces, the torque and the squeeze film's radius (sei_integrator.hpp).
#include "physics/sei_integrator.hpp"

#include <algorithm>
#include <vector>
#include <numbers>

#include "physics/forces.hpp"
#include "physics/radial_rule.hpp"
#include "physics/squeeze_film.hpp"
#include "physics/sei_patches.hpp"

namespace bubbledem::sei {

Integrator::Integrator(const SeiLaws& laws, const Eigen::Matrix3d& R, const Vector3d& x,
                       double R_b, double h_min, const SeiSettings& s)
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

// A face triangle (body frame) whose smallest gap, at its point closest to the bubble
// centre, is h_low: one leaf if its gap varies within the tolerance (the largest is at a
// corner), else the exact rule about the perpendicular's foot.
template <class Patch>
void Integrator::face(const Patch& patch, const FlatTriangle& t, double h_low) {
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

template void Integrator::face<FacePatch>(const FacePatch&, const FlatTriangle&, double);

// An edge cylinder by the same rule.
void Integrator::cylinder_patch(const CylinderPatch& c) {
  nodes_.clear();
  cylinder_patch_nodes(c, o_body_, R_b_, h_range_, breaks_, nodes_);
  add_nodes();
}

// A vertex sphere by the same rule; false if it must be subdivided instead.
bool Integrator::sphere_patch(const SpherePatch& s) {
  nodes_.clear();
  if (!sphere_patch_nodes(s, o_body_, R_b_, h_range_, breaks_, nodes_)) return false;
  add_nodes();
  return true;
}

// The rule's nodes (body frame) into the faces' sums.
void Integrator::add_nodes() {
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

SeiResult Integrator::finish() {
  s3_ += R_ * face_s3_;  // the rules' sums are in the body frame
  sEc_ += R_ * face_sEc_;
  sEs_ += R_ * face_sEs_;
  // van der Waals and hydrophobic pressures are -A/(6 pi h^3) and -K/(6 pi h^3); their sum
  // and the lubrication weight get a paraboloidal gap's tail beyond h_cube (sei.hpp).
  double tail = h0_ / h_cube_, restore = 1 / (1 - tail * tail);
  if (laws_.van_der_waals) out_.force[0] = (-restore * laws_.A_J / (6 * std::numbers::pi)) * s3_;
  out_.double_layer_terms = {sEc_, sEs_};
  out_.force[1] = sEc_ + sEs_;
  if (laws_.hydrophobic) out_.force[2] = (-restore * laws_.K_J / (6 * std::numbers::pi)) * s3_;
  Vector3d total = out_.force[0] + out_.force[1] + out_.force[2];
  out_.torque = -x_.cross(total);  // every element force passes through the bubble centre
  if (h_film_ > 0) {
    SqueezeFilmInput film{h0_, h_film_, laws_.cutoff_m};
    out_.lubrication_radius_m = squeeze_film({{&out_.film}, {&out_.film_far}}, film).radius_m;
  }
  return out_;
}

}  // namespace bubbledem::sei
