#include "bubbledem/physics/surface_forces.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>

#include "bubbledem/physics/plate_laws.hpp"

namespace bubbledem {

SeiLaws sei_laws(const Params& p, const Derived& d) {
  SeiLaws l;
  l.A_J = d.A_J;
  l.K_J = d.K_J;
  l.eps_r = p.relative_permittivity;
  l.kappa_1_m = d.kappa_1_m;
  l.psi_p_V = d.psi_p_V;
  l.psi_b_V = d.psi_b_V;
  l.cutoff_m = p.surface_force_cutoff_m;
  l.van_der_waals = p.on(Force::van_der_waals);
  l.double_layer = p.on(Force::double_layer);
  l.hydrophobic = p.on(Force::hydrophobic);
  return l;
}

namespace {

// The rotation about the bubble centre that carries the stored direction to x's.
Eigen::Matrix3d orbit(const SeiCache& c, const Eigen::Vector3d& x) {
  return Eigen::Quaterniond::FromTwoVectors(c.direction, x.normalized()).toRotationMatrix();
}

// How far the particle has turned relative to the bubble (rad): the angle of its rotation
// since the stored pose, seen from a frame that follows its direction from the bubble
// centre (zero for a particle that turns with its orbit: the same surface faces the bubble).
double relative_turn(const SeiCache& c, const SurfaceFilm& film, const Eigen::Vector3d& x) {
  Eigen::Matrix3d change = orbit(c, x).transpose() * film.rotation * c.rotation.transpose();
  return std::acos(std::clamp(0.5 * (change.trace() - 1), -1.0, 1.0));
}

bool reusable(const SeiCache& c, const SurfaceFilm& film, const Eigen::Vector3d& x, double h_s) {
  if (!c.valid) return false;
  double lever = std::min(c.extent_m, 2 * std::sqrt(c.extent_m * h_s));
  return relative_turn(c, film, x) * lever <= c.gap_fraction * h_s;
}

// The integration at gap h_t carried to gap h by Derjaguin's gap dependence, F ~ E(h) for
// each law (each double-layer term apart), turned by `turn`; centre x.
SeiResult carried(SeiResult r, const Params& p, const Derived& d, const Eigen::Matrix3d& turn,
                  const Eigen::Vector3d& x, double h) {
  const double h_t = r.h0_m;
  plate::DoubleLayer edl(p.relative_permittivity, d.kappa_1_m, d.psi_p_V, d.psi_b_V);
  auto [cross_t, squares_t] = edl.energy_terms_J_m2(h_t);
  auto [cross, squares] = edl.energy_terms_J_m2(h);
  double inverse_square = (h_t / h) * (h_t / h);
  r.force[0] = inverse_square * (turn * r.force[0]);
  r.force[2] = inverse_square * (turn * r.force[2]);
  r.double_layer_terms[0] = (cross_t != 0 ? cross / cross_t : 0) * (turn * r.double_layer_terms[0]);
  r.double_layer_terms[1] = (squares_t != 0 ? squares / squares_t : 0) * (turn * r.double_layer_terms[1]);
  r.force[1] = r.double_layer_terms[0] + r.double_layer_terms[1];
  r.torque = -x.cross(r.force[0] + r.force[1] + r.force[2]);
  return r;
}

// Beyond the lubrication shape gap h_s: the integration with the particle moved along the
// normal to the gap h_s, reused while its pose relative to the bubble holds.
SeiResult beyond_shape_gap(const Params& p, const Derived& d, const SurfaceFilm& film,
                           const Eigen::Vector3d& x, const Gap& gap) {
  const double h_s = p.lubrication_shape_gap_m;
  SeiCache* c = film.cache;
  if (c && reusable(*c, film, x, h_s)) {
    ++c->reused;
    return carried(c->result, p, d, orbit(*c, x), x, gap.h_m);
  }
  // Moved by the exact rounded-hull gap. (The simulation's gap is certified to 0.01 nm now,
  // gap.hpp, and would do; it shifts knife-edge cases of the study, so it is kept as is.)
  double h = rounded_hull_gap(*film.geometry, film.rotation, x, p.bubble_radius_m);
  Eigen::Vector3d x_s = x - (h - h_s) * gap.n;
  SeiResult r = integrate_surface(*film.geometry, sei_laws(p, d), film.rotation, x_s,
                                  p.bubble_radius_m);
  if (c) {
    ++c->integrated;
    c->valid = true;
    c->rotation = film.rotation;
    c->direction = x.normalized();
    c->result = r;
  }
  return carried(r, p, d, Eigen::Matrix3d::Identity(), x, gap.h_m);
}

SeiResult integrate(const Params& p, const Derived& d, const SurfaceFilm& film,
                    const Eigen::Vector3d& x, const Gap& gap) {
  if (gap.h_m > p.lubrication_shape_gap_m) return beyond_shape_gap(p, d, film, x, gap);
  if (film.cache) film.cache->valid = false;
  return integrate_surface(*film.geometry, sei_laws(p, d), film.rotation, x, p.bubble_radius_m);
}

}  // namespace

SurfaceFilmForces surface_film_forces(const Params& p, const Derived& d, const SurfaceFilm& film,
                                      const Eigen::Vector3d& x, const Gap& gap) {
  SurfaceFilmForces out;
  if (gap.h_m >= d.h_L) return out;
  SeiResult r = integrate(p, d, film, x, gap);
  out.force = r.force;
  out.torque = r.torque;
  out.lubrication_radius_m = r.lubrication_radius_m;
  // |dF/dh| as for the paper's laws: 2F/h for the inverse-square (integrated) forces, about
  // 2 kappa F for the double layer.
  double h = gap.h_m;
  if (h > p.surface_force_cutoff_m)
    out.stiffness_N_m = 2 * (std::abs(r.force[0].dot(gap.n)) + std::abs(r.force[2].dot(gap.n))) / h +
                        2 * d.kappa_1_m * std::abs(r.force[1].dot(gap.n));
  return out;
}

}  // namespace bubbledem
