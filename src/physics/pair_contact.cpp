// Particle-particle laws of a swarm (pair_contact.hpp, docs/swarm.md): a linear or Hertz
// spring-dashpot, Coulomb friction with Cundall & Strack's tangential spring (or without, a
// regularized viscous law) and pairwise squeeze-film lubrication.
#include "bubbledem/physics/pair_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bubbledem {
namespace {

constexpr double kPi = std::numbers::pi;

// -ln e / sqrt(pi^2 + ln^2 e): the damping ratio zeta of a linear spring-dashpot whose
// restitution is e (the half-period of the damped oscillator, x(t) = e^{-zeta w t} sin(w_d t):
// e = exp(-pi zeta / sqrt(1 - zeta^2))). 0 for e >= 1.
double damping_ratio(double e) {
  if (e >= 1) return 0;
  double l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
}

// Hertz (Johnson, Contact Mechanics, 1985, eq. 4.22-4.23) for two spheres of the same
// material: E* = E / (2 (1 - nu^2)), F = (4/3) E* sqrt(R*) delta^{3/2} = k_n delta^{3/2}.
double hertz_k_n(const PairSettings& s, const PairBodies& b) {
  double e_star = s.youngs_modulus_Pa / (2 * (1 - s.poisson_ratio * s.poisson_ratio));
  return 4.0 / 3.0 * e_star * std::sqrt(b.reduced_radius_m());
}

// Tsuji, Tanaka & Ishida (1992, Powder Technol. 71, 239) damping c = alpha(e) sqrt(m* k_n)
// delta^{1/4}: with it the restitution depends on e alone, not on the impact speed. Tsuji
// gave alpha(e) as a curve; we use its closed form alpha = sqrt(5) zeta(e) (Antypov & Elliott,
// EPL 94, 50004 (2011); the LIGGGHTS Hertz model, gamma_n = 2 sqrt(5/6) zeta sqrt(m* S_n) with
// S_n = 2 E* sqrt(R* delta) = (3/2) k_n delta^{1/2}). Integrated, it gives the restitution e
// to 4e-7 for e = 0.1, 0.5, 0.9 (tests/physics/test_pair_contact.cpp). e = 1 gives 0.
double tsuji_alpha(double e) { return std::sqrt(5.0) * damping_ratio(e); }

// Reynolds' squeeze film between two spheres (Taylor; Kim & Karrila, Microhydrodynamics,
// 1991, sec. 9.3): F = 6 pi mu R*^2 v / h, R* = R_a R_b / (R_a + R_b); for equal spheres
// 3 pi mu R^2 v / (2 h). The gap is kept at least min_gap (roughness; in contact the min gap),
// and the film is cut off (0) from the range on: a hard cut-off like the single-particle
// model's h_L.
double lubrication_N_s_m(const PairSettings& s, const PairBodies& b, double h_m) {
  if (!s.lubrication) return 0;
  double range = s.lubrication_range_diameters * 2 * std::min(b.radius_a_m, b.radius_b_m);
  if (h_m >= range) return 0;
  double r = b.reduced_radius_m();
  return 6 * kPi * b.viscosity_Pa_s * r * r / std::max(h_m, s.lubrication_min_gap_m);
}

// The smallest overlap at which a Hertz contact's stiffness is evaluated for the step, a
// fraction of R* (k ~ delta^{1/2} vanishes at first touch).
constexpr double kHertzFloorReducedRadii = 1e-6;

// A pair's contact law (swarm.pair.contact_model): the elastic spring and dashpot of an
// overlap delta > 0, the tangential spring's stiffness and the stiffness the step resolves.
class PairLaw {
 public:
  virtual ~PairLaw() = default;
  virtual const char* name() const = 0;
  virtual void add_normal(const PairSettings& s, const PairBodies& b, double delta,
                          PairNormalLaw& law) const = 0;
  virtual double tangential_stiffness_N_m(const PairSettings& s, const PairBodies& b,
                                          double h_m) const = 0;
  virtual double step_stiffness_N_m(const PairSettings& s, const PairBodies& b,
                                    double h_m) const = 0;
};

// f = k delta - c v_n: the linear spring-dashpot (Cundall & Strack 1979).
class LinearPair final : public PairLaw {
 public:
  const char* name() const override { return "linear"; }
  void add_normal(const PairSettings& s, const PairBodies& b, double delta,
                  PairNormalLaw& law) const override {
    law.spring_N = s.stiffness_N_m * delta;
    law.stiffness_N_m = s.stiffness_N_m;
    law.damping_N_s_m += linear_dashpot_N_s_m(s.restitution, b.reduced_mass_kg(), s.stiffness_N_m);
  }
  double tangential_stiffness_N_m(const PairSettings& s, const PairBodies&,
                                  double) const override {
    return s.tangential_stiffness_ratio * s.stiffness_N_m;
  }
  double step_stiffness_N_m(const PairSettings& s, const PairBodies&, double) const override {
    return s.stiffness_N_m;
  }
};

// f = k_n delta^{3/2} - alpha sqrt(m* k_n) delta^{1/4} v_n; d/d delta = (3/2) k_n
// delta^{1/2} = 2 E* sqrt(R* delta). The tangential spring: Mindlin's (1949) no-slip
// 8 G* sqrt(R* delta) (pair_contact.hpp).
class HertzPair final : public PairLaw {
 public:
  const char* name() const override { return "hertz"; }
  void add_normal(const PairSettings& s, const PairBodies& b, double delta,
                  PairNormalLaw& law) const override {
    double k_n = hertz_k_n(s, b);
    law.spring_N = k_n * delta * std::sqrt(delta);
    law.stiffness_N_m = 1.5 * k_n * std::sqrt(delta);
    double alpha = tsuji_alpha(s.restitution);
    law.damping_N_s_m += alpha * std::sqrt(b.reduced_mass_kg() * k_n) * std::sqrt(std::sqrt(delta));
  }
  double tangential_stiffness_N_m(const PairSettings& s, const PairBodies& b,
                                  double h_m) const override {
    const double nu = s.poisson_ratio;
    const double g_star = s.youngs_modulus_Pa / (2 * (1 + nu)) / (2 * (2 - nu));
    const double delta = std::max(-h_m, kHertzFloorReducedRadii * b.reduced_radius_m());
    return 8 * g_star * std::sqrt(b.reduced_radius_m() * delta);
  }
  double step_stiffness_N_m(const PairSettings& s, const PairBodies& b,
                            double h_m) const override {
    double delta = std::max(-h_m, kHertzFloorReducedRadii * b.reduced_radius_m());
    return 1.5 * hertz_k_n(s, b) * std::sqrt(delta);
  }
};

// The factory: the only place that reads swarm.pair.contact_model.
const PairLaw& pair_law(PairContactModel model) {
  static const LinearPair linear;
  static const HertzPair hertz;
  if (model == PairContactModel::hertz) return hertz;
  return linear;
}

}  // namespace

const char* pair_contact_model_name(PairContactModel model) { return pair_law(model).name(); }

double linear_dashpot_N_s_m(double restitution, double reduced_mass_kg, double stiffness_N_m) {
  return 2 * damping_ratio(restitution) * std::sqrt(reduced_mass_kg * stiffness_N_m);
}

PairNormalLaw pair_normal_law(const PairSettings& s, const PairBodies& b, double h_m) {
  PairNormalLaw law;
  law.damping_N_s_m = lubrication_N_s_m(s, b, h_m);
  if (h_m >= 0) return law;
  law.in_contact = true;
  pair_law(s.contact).add_normal(s, b, -h_m, law);
  return law;
}

Eigen::Vector3d pair_friction_on_a_N(const PairSettings& s, double normal_force_N,
                                     double regularization_N_s_m,
                                     const Eigen::Vector3d& v_t_a_rel_b_m_s) {
  double speed = v_t_a_rel_b_m_s.norm();
  if (s.friction_coefficient <= 0 || normal_force_N <= 0 || speed == 0)
    return Eigen::Vector3d::Zero();
  // Coulomb's bound mu f_n while sliding, a viscous gamma_t |v_t| below it (the regularized
  // Coulomb law, e.g. Cundall & Strack 1979 with a dashpot in place of the tangential spring).
  double magnitude = std::min(s.friction_coefficient * normal_force_N,
                              regularization_N_s_m * speed);
  return -magnitude / speed * v_t_a_rel_b_m_s;
}

double pair_tangential_stiffness_N_m(const PairSettings& s, const PairBodies& b, double h_m) {
  if (!s.tangential_spring || h_m >= 0) return 0;
  return pair_law(s.contact).tangential_stiffness_N_m(s, b, h_m);
}

TangentialOutcome pair_tangential_force(const PairSettings& s, double normal_force_N,
                                        double stiffness_N_m, double damping_N_s_m,
                                        const Eigen::Vector3d& stretch_m,
                                        const Eigen::Vector3d& v_t_a_rel_b_m_s) {
  TangentialOutcome out;
  const double cap = s.friction_coefficient * std::max(normal_force_N, 0.0);
  if (cap <= 0) return out;  // frictionless, or not pressed: the spring lets go
  const Eigen::Vector3d f = -stiffness_N_m * stretch_m - damping_N_s_m * v_t_a_rel_b_m_s;
  const double magnitude = f.norm();
  out.force_on_a_N = f;
  out.stretch_m = stretch_m;
  if (magnitude <= cap) return out;
  out.sliding = true;
  out.force_on_a_N = f * (cap / magnitude);
  out.stretch_m = -(out.force_on_a_N + damping_N_s_m * v_t_a_rel_b_m_s) / stiffness_N_m;
  return out;
}

Eigen::Vector3d rotated_stretch_m(const Eigen::Vector3d& stretch_m, const Eigen::Vector3d& n) {
  const Eigen::Vector3d in_plane = stretch_m - stretch_m.dot(n) * n;
  const double length = in_plane.norm();
  return length > 0 ? Eigen::Vector3d(in_plane * (stretch_m.norm() / length)) : in_plane;
}

double pair_step_limit_s(const PairSettings& s, const PairBodies& b, double h_m, double v_n_m_s,
                         double gap_fraction) {
  double m = b.reduced_mass_kg();
  if (h_m < 0) {
    // A twentieth of the half-period pi sqrt(m*/k) at the present stiffness (Hertz: at least
    // that of an overlap of kHertzFloorReducedRadii R*, so that it is finite at first touch).
    const double k = pair_law(s.contact).step_stiffness_N_m(s, b, h_m);
    double limit = kPi * std::sqrt(m / k) / s.steps_per_contact;
    if (double k_t = pair_tangential_stiffness_N_m(s, b, h_m); k_t > 0)
      limit = std::min(limit, kPi * std::sqrt(2 * m / (7 * k_t)) / s.steps_per_contact);
    return limit;
  }
  // Approaching within the lubrication range (measured whether or not the film is on, so that
  // an approach is resolved before contact): close at most gap_fraction of the gap above the
  // roughness.
  double range = s.lubrication_range_diameters * 2 * std::min(b.radius_a_m, b.radius_b_m);
  if (v_n_m_s < 0 && h_m < range)
    return gap_fraction * std::max(h_m, s.lubrication_min_gap_m) / -v_n_m_s;
  return std::numeric_limits<double>::infinity();
}

}  // namespace bubbledem
