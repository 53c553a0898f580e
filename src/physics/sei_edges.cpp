// The hull's edge cylinders into the integrator: an edge's window of parameters within the
// force range, the squeeze-film factor of its elliptic gap, and the edges' traversal, by the
// radial rule or by subdivision in rectangles.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "physics/forces.hpp"
#include "physics/squeeze_film.hpp"
#include "physics/sei_integrator.hpp"
#include "physics/sei_patches.hpp"

namespace bubbledem::sei {
namespace {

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
  double psi = c <= -1 ? std::numbers::pi : std::acos(c);
  w.f0 = phi, w.f1 = 0;  // the hull of [f_dir - psi, f_dir + psi] (mod 2 pi) within [0, phi]
  for (double shift : {-2 * std::numbers::pi, 0.0, 2 * std::numbers::pi}) {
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

}  // namespace

// Each edge's window is cut into pieces about 8 times as long as its arc r_e Phi is wide
// (Phi taken as at least 1 rad), so that pieces far out of range are skipped whole; the
// rectangles' directional splitting does the rest.
void integrate_edges(Integrator& in, const SurfaceGeometry& g, double R_b,
                     SeiSettings::Rule rule) {
  const Vector3d& o = in.bubble_centre_body();
  double r_e = g.edge_radius_m;
  for (int i : in.near_patches(g.edge_tree, R_b)) {
    const auto& e = g.edges[i];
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

}  // namespace bubbledem::sei
