#pragma once
// Particle-particle interaction laws of a swarm (docs/swarm.md): a contact spring-dashpot
// (linear, or Hertz with Tsuji's damping), Coulomb friction with or without a tangential
// spring, and pairwise squeeze-film lubrication with the pair's reduced radius. Pure
// functions of one pair's geometry, relative velocity and (the spring) stretch.
//
// Conventions: n is the unit normal from particle a to particle b; h the signed surface gap
// (negative: overlap, delta = -h); v_n = n . (v_b(c) - v_a(c)) the relative normal velocity
// at the contact (negative when approaching). The normal force on b is +f n, on a -f n.
#include <Eigen/Core>

#include "bubbledem/swarm_settings.hpp"

namespace bubbledem {

struct PairGeometry {
  double h_m = 0;           // signed surface gap
  Eigen::Vector3d n;        // unit, from a towards b
  Eigen::Vector3d c_a, c_b; // closest (deepest) points on a and b, world
  Eigen::Vector3d contact() const { return 0.5 * (c_a + c_b); }
};

struct PairBodies {
  double mass_a_kg = 0, mass_b_kg = 0;
  double radius_a_m = 0, radius_b_m = 0;  // equivalent radii (curvature at the contact)
  double viscosity_Pa_s = 1e-3;
  double reduced_mass_kg() const { return mass_a_kg * mass_b_kg / (mass_a_kg + mass_b_kg); }
  double reduced_radius_m() const { return radius_a_m * radius_b_m / (radius_a_m + radius_b_m); }
};

// One pair's normal law, split for the linearly implicit step (force_model.hpp):
//   f = spring_N - damping_N_s_m * v_n     (the repulsive normal force on b along n)
// with stiffness_N_m = d spring / d delta for the implicit spring and the step control.
struct PairNormalLaw {
  double spring_N = 0;        // the elastic part at the present overlap (0 when apart)
  double stiffness_N_m = 0;   // d spring_N / d delta
  double damping_N_s_m = 0;   // dashpot (in contact) + lubrication (within range)
  bool in_contact = false;
};

PairNormalLaw pair_normal_law(const PairSettings& s, const PairBodies& b, double h_m);

// The contact law's name ("linear", "hertz"), as swarm.pair.contact_model spells it.
const char* pair_contact_model_name(PairContactModel model);

// The linear dashpot that gives restitution e exactly for the linear spring k and reduced
// mass m: c = 2 zeta sqrt(m k), zeta = -ln e / sqrt(pi^2 + ln^2 e).
double linear_dashpot_N_s_m(double restitution, double reduced_mass_kg, double stiffness_N_m);

// Coulomb friction, regularized viscous below sliding: the tangential force on a, opposing
// the tangential relative velocity of a against b, of magnitude
// min(mu |f_n|, gamma_t |v_t|) with gamma_t the normal law's damping (or its critical value).
Eigen::Vector3d pair_friction_on_a_N(const PairSettings& s, double normal_force_N,
                                     double regularization_N_s_m,
                                     const Eigen::Vector3d& v_t_a_rel_b_m_s);

// The tangential spring's stiffness k_t while in contact (h < 0; 0 when apart or the spring
// is off): linear, tangential_stiffness_ratio x k_n; Hertz, Mindlin's (1949) no-slip
// 8 G* sqrt(R* delta), G* = G / (2 (2 - nu)), G = E / (2 (1 + nu)) for two spheres of the same
// material, which is 2 (1 - nu) / (2 - nu) of Hertz's normal stiffness 2 E* sqrt(R* delta).
double pair_tangential_stiffness_N_m(const PairSettings& s, const PairBodies& b, double h_m);

// Cundall & Strack's tangential law on a, from the spring's stretch xi (a's contact point's
// displacement against b's since the contact began, in the tangent plane) and the tangential
// relative velocity v_t of a against b: F = -k_t xi - gamma_t v_t, capped at mu |f_n|; when
// capped (sliding) the stretch is cut to what the cap holds, xi = -(F + gamma_t v_t) / k_t.
struct TangentialOutcome {
  Eigen::Vector3d force_on_a_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d stretch_m = Eigen::Vector3d::Zero();  // xi after the cap
  bool sliding = false;
};
TangentialOutcome pair_tangential_force(const PairSettings& s, double normal_force_N,
                                        double stiffness_N_m, double damping_N_s_m,
                                        const Eigen::Vector3d& stretch_m,
                                        const Eigen::Vector3d& v_t_a_rel_b_m_s);

// A stretch carried to the present tangent plane (normal n): its normal part removed and its
// length kept (the contact frame's rotation, Luding 2008).
Eigen::Vector3d rotated_stretch_m(const Eigen::Vector3d& stretch_m, const Eigen::Vector3d& n);

// The largest step that resolves the pair: a twentieth of the contact's period (linear:
// pi sqrt(m/k); Hertz: at the present stiffness) and of its tangential spring's,
// pi sqrt(2 m* / (7 k_t)) (a sphere pair's contact point's effective mass), and an approach
// closing at most gap_fraction of the gap above the roughness. Infinity for a pair beyond every range.
double pair_step_limit_s(const PairSettings& s, const PairBodies& b, double h_m, double v_n_m_s,
                         double gap_fraction);

}  // namespace bubbledem
