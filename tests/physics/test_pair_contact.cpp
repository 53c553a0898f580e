// The pair laws of a swarm (physics/pair_contact.hpp) against closed forms: the linear
// spring-dashpot's restitution and contact time, Hertz's contact time and largest overlap,
// the squeeze film between two spheres, Coulomb friction and the step limits. The collisions
// are integrated here with RK4 on the laws' numbers: m* delta'' = -spring - damping delta'.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>

#include "bubbledem/physics/pair_contact.hpp"

using namespace bubbledem;

namespace {

constexpr double kPi = std::numbers::pi;

struct Impact {
  double duration_s = 0, rebound_m_s = 0, max_overlap_m = 0;
};

// delta'' for the law (lubrication off): the relative normal velocity is v_n = -delta'.
double acceleration(const PairSettings& s, const PairBodies& b, double delta, double rate) {
  PairNormalLaw law = pair_normal_law(s, b, -delta);
  return -(law.spring_N + law.damping_N_s_m * rate) / b.reduced_mass_kg();
}

struct State {
  double x, v;
};

State rk4(const PairSettings& s, const PairBodies& b, State y, double dt) {
  auto f = [&](State z) { return State{z.v, acceleration(s, b, z.x, z.v)}; };
  State k1 = f(y), k2 = f({y.x + dt / 2 * k1.x, y.v + dt / 2 * k1.v});
  State k3 = f({y.x + dt / 2 * k2.x, y.v + dt / 2 * k2.v});
  State k4 = f({y.x + dt * k3.x, y.v + dt * k3.v});
  return {y.x + dt / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
          y.v + dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v)};
}

// From first touch at speed v0 to separation (delta back to 0), the end found by bisection on
// the last step's length. The law is evaluated at h = -delta, so the dashpot is off at the
// first stage (h = 0 is not contact): an O(dt) error, 4e-6 in e at dt = t_c / 40000.
Impact collide(const PairSettings& s, const PairBodies& b, double v0, double dt) {
  State y{0, v0};
  Impact out;
  double t = 0;
  for (;;) {
    State next = rk4(s, b, y, dt);
    if (next.x <= 0 && t > 0) break;
    y = next, t += dt;
    out.max_overlap_m = std::max(out.max_overlap_m, y.x);
  }
  double lo = 0, hi = dt;
  for (int i = 0; i < 60; ++i) {
    double mid = 0.5 * (lo + hi);
    (rk4(s, b, y, mid).x > 0 ? lo : hi) = mid;
  }
  out.duration_s = t + hi;
  out.rebound_m_s = -rk4(s, b, y, hi).v;
  return out;
}

PairBodies bodies(double ra, double rb, double ma, double mb) {
  PairBodies b;
  b.radius_a_m = ra, b.radius_b_m = rb, b.mass_a_kg = ma, b.mass_b_kg = mb;
  return b;
}

}  // namespace

TEST_CASE("pair linear spring-dashpot: restitution e and the damped half-period", "[pair]") {
  PairSettings s;
  s.lubrication = false;
  s.stiffness_N_m = 20;
  PairBodies b = bodies(50e-6, 30e-6, 1.2e-9, 0.4e-9);
  double m = b.reduced_mass_kg(), v0 = 0.05;
  for (double e : {0.1, 0.5, 0.9}) {
    s.restitution = e;
    double c = linear_dashpot_N_s_m(e, m, s.stiffness_N_m);
    double t_c = kPi / std::sqrt(s.stiffness_N_m / m - std::pow(c / (2 * m), 2));
    Impact imp = collide(s, b, v0, t_c / 40000);
    INFO("e = " << e << ": rebound ratio - e " << imp.rebound_m_s / v0 - e << ", t/t_c - 1 = "
                << imp.duration_s / t_c - 1);
    CHECK(std::abs(imp.rebound_m_s / v0 - e) < 1e-4);
    CHECK(std::abs(imp.duration_s / t_c - 1) < 1e-6);
  }
  CHECK(linear_dashpot_N_s_m(1.0, m, s.stiffness_N_m) == 0);
}

TEST_CASE("pair Hertz contact (e = 1): Hertz's contact time and largest overlap", "[pair]") {
  PairSettings s;
  s.lubrication = false;
  s.contact = PairContactModel::hertz;
  s.restitution = 1;
  s.youngs_modulus_Pa = 1e8, s.poisson_ratio = 0.25;
  PairBodies b = bodies(50e-6, 30e-6, 1.2e-9, 0.4e-9);
  double m = b.reduced_mass_kg(), r = b.reduced_radius_m();
  double e_star = s.youngs_modulus_Pa / (2 * (1 - s.poisson_ratio * s.poisson_ratio));
  for (double v0 : {0.01, 0.2}) {
    double t_c = 2.868 * std::pow(m * m / (r * e_star * e_star * v0), 0.2);
    double d_max = std::pow(15 * m * v0 * v0 / (16 * e_star * std::sqrt(r)), 0.4);
    Impact imp = collide(s, b, v0, t_c / 20000);
    INFO("Hertz v0 = " << v0 << ": t/t_c - 1 = " << imp.duration_s / t_c - 1 << ", dmax/d - 1 = "
                       << imp.max_overlap_m / d_max - 1);
    CHECK(std::abs(imp.duration_s / t_c - 1) < 5e-3);
    CHECK(std::abs(imp.max_overlap_m / d_max - 1) < 1e-6);
    CHECK(std::abs(imp.rebound_m_s / v0 - 1) < 1e-8);
    // The stiffness is d spring / d delta = 2 E* sqrt(R* delta).
    PairNormalLaw law = pair_normal_law(s, b, -d_max);
    CHECK(law.stiffness_N_m == Approx(2 * e_star * std::sqrt(r * d_max)).epsilon(1e-12));
    CHECK(law.damping_N_s_m == 0);
  }
}

TEST_CASE("pair Hertz-Tsuji: the restitution is speed-independent and near e", "[pair]") {
  PairSettings s;
  s.lubrication = false;
  s.contact = PairContactModel::hertz;
  PairBodies b = bodies(50e-6, 50e-6, 1e-9, 1e-9);
  double m = b.reduced_mass_kg(), r = b.reduced_radius_m();
  double e_star = s.youngs_modulus_Pa / (2 * (1 - s.poisson_ratio * s.poisson_ratio));
  for (double e : {0.1, 0.5, 0.9}) {
    s.restitution = e;
    double ratio[2], v0s[2] = {0.01, 0.3};
    for (int i = 0; i < 2; ++i) {
      double t_c = 2.868 * std::pow(m * m / (r * e_star * e_star * v0s[i]), 0.2);
      ratio[i] = collide(s, b, v0s[i], t_c / 20000).rebound_m_s / v0s[i];
    }
    INFO("e = " << e << ": restitution " << ratio[0] << " at 0.01 m/s, " << ratio[1]
                << " at 0.3 m/s");
    CHECK(std::abs(ratio[0] - ratio[1]) < 1e-7);  // Tsuji's delta^{1/4}: scale-free
    CHECK(std::abs(ratio[0] - e) < 1e-5);  // alpha(e) = sqrt(5) zeta(e): measured 4e-7
  }
}

TEST_CASE("pair lubrication: 6 pi mu R*^2 / h, cut off beyond the range, clamped", "[pair]") {
  PairSettings s;
  s.lubrication_range_diameters = 0.1, s.lubrication_min_gap_m = 10e-9;
  PairBodies b = bodies(50e-6, 20e-6, 1e-9, 1e-9);
  b.viscosity_Pa_s = 1.3e-3;
  double r_star = 50e-6 * 20e-6 / 70e-6, range = 0.1 * 2 * 20e-6;
  for (double h : {20e-9, 1e-6, 3.9e-6}) {
    PairNormalLaw law = pair_normal_law(s, b, h);
    CHECK(law.damping_N_s_m == Approx(6 * kPi * 1.3e-3 * r_star * r_star / h).epsilon(1e-12));
    CHECK(!law.in_contact);
    CHECK(law.spring_N == 0);
  }
  CHECK(pair_normal_law(s, b, range * 1.001).damping_N_s_m == 0);
  double clamped = 6 * kPi * 1.3e-3 * r_star * r_star / 10e-9;
  CHECK(pair_normal_law(s, b, 2e-9).damping_N_s_m == Approx(clamped).epsilon(1e-12));
  // In contact: the film at the min gap plus the dashpot.
  s.restitution = 1;
  CHECK(pair_normal_law(s, b, -1e-9).damping_N_s_m == Approx(clamped).epsilon(1e-12));
  // Equal spheres: 3 pi mu R^2 / (2 h).
  PairBodies eq = bodies(40e-6, 40e-6, 1e-9, 1e-9);
  eq.viscosity_Pa_s = 1e-3;
  CHECK(pair_normal_law(s, eq, 1e-6).damping_N_s_m ==
        Approx(3 * kPi * 1e-3 * 40e-6 * 40e-6 / (2 * 1e-6)).epsilon(1e-12));
  s.lubrication = false;
  CHECK(pair_normal_law(s, eq, 1e-6).damping_N_s_m == 0);
}

TEST_CASE("pair friction: min(mu f_n, gamma |v_t|) against v_t", "[pair]") {
  PairSettings s;
  s.friction_coefficient = 0.3;
  Eigen::Vector3d v(0.3, -0.4, 0);  // |v| = 0.5
  // Sliding: Coulomb's mu f_n.
  Eigen::Vector3d f = pair_friction_on_a_N(s, 2e-6, 1.0, v);
  CHECK(f.norm() == Approx(0.3 * 2e-6).epsilon(1e-14));
  CHECK((f.normalized() + v.normalized()).norm() < 1e-14);
  // Sticking (slow): viscous gamma |v_t|.
  Eigen::Vector3d slow = 1e-9 * v;
  f = pair_friction_on_a_N(s, 2e-6, 1.0, slow);
  CHECK(f.norm() == Approx(1.0 * 0.5e-9).epsilon(1e-14));
  CHECK((f.normalized() + v.normalized()).norm() < 1e-14);
  CHECK(pair_friction_on_a_N(s, 0.0, 1.0, v).norm() == 0);
  CHECK(pair_friction_on_a_N(s, -1e-6, 1.0, v).norm() == 0);
  CHECK(pair_friction_on_a_N(s, 2e-6, 1.0, Eigen::Vector3d::Zero()).norm() == 0);
  s.friction_coefficient = 0;
  CHECK(pair_friction_on_a_N(s, 2e-6, 1.0, v).norm() == 0);
}

TEST_CASE("pair step limit: a twentieth of the contact, the approach, else none", "[pair]") {
  PairSettings s;
  s.stiffness_N_m = 20;
  PairBodies b = bodies(50e-6, 50e-6, 1e-9, 3e-9);
  double m = b.reduced_mass_kg();
  CHECK(pair_step_limit_s(s, b, -1e-8, -0.1, 0.1) ==
        Approx(kPi * std::sqrt(m / 20) / 20).epsilon(1e-12));
  CHECK(pair_step_limit_s(s, b, 1e-6, -0.1, 0.1) == Approx(0.1 * 1e-6 / 0.1).epsilon(1e-12));
  CHECK(pair_step_limit_s(s, b, 1e-9, -0.1, 0.1) == Approx(0.1 * 10e-9 / 0.1).epsilon(1e-12));
  double inf = std::numeric_limits<double>::infinity();
  CHECK(pair_step_limit_s(s, b, 1e-6, 0.1, 0.1) == inf);       // receding
  CHECK(pair_step_limit_s(s, b, 20e-6, -0.1, 0.1) == inf);     // beyond the range (10 um)
  s.contact = PairContactModel::hertz;
  s.tangential_spring = false;
  double e_star = s.youngs_modulus_Pa / (2 * (1 - s.poisson_ratio * s.poisson_ratio));
  double k = 2 * e_star * std::sqrt(25e-6 * 1e-8);  // at delta = 10 nm
  CHECK(pair_step_limit_s(s, b, -1e-8, -0.1, 0.1) ==
        Approx(kPi * std::sqrt(m / k) / 20).epsilon(1e-12));
  CHECK(std::isfinite(pair_step_limit_s(s, b, -1e-300, 0.0, 0.1)));
  // With Mindlin's spring, k_t = 2 (1 - nu) / (2 - nu) k: the tangential period, pi
  // sqrt(2 m* / (7 k_t)), is the shorter.
  s.tangential_spring = true;
  const double k_t = 2 * (1 - s.poisson_ratio) / (2 - s.poisson_ratio) * k;
  CHECK(pair_step_limit_s(s, b, -1e-8, -0.1, 0.1) ==
        Approx(kPi * std::sqrt(2 * m / (7 * k_t)) / 20).epsilon(1e-12));
}

TEST_CASE("the tangential spring: ratio x k_n, Mindlin's no-slip stiffness, none apart", "[pair]") {
  PairSettings s;
  s.stiffness_N_m = 20;
  const PairBodies b = bodies(40e-6, 60e-6, 1e-9, 3e-9);  // R* = 24 um
  CHECK(pair_tangential_stiffness_N_m(s, b, -1e-8) == Approx(20.0 * 2 / 7).epsilon(1e-15));
  s.tangential_stiffness_ratio = 0.5;
  CHECK(pair_tangential_stiffness_N_m(s, b, -1e-8) == Approx(10.0).epsilon(1e-15));
  CHECK(pair_tangential_stiffness_N_m(s, b, 1e-9) == 0);  // apart
  s.contact = PairContactModel::hertz;
  for (double nu : {0.0, 0.25, 0.45}) {
    s.poisson_ratio = nu;
    // Mindlin (1949; Johnson, Contact Mechanics, eq. 7.41): k_t = 8 a G / (2 (2 - nu)) for two
    // spheres of shear modulus G, a = sqrt(R* delta); against Hertz's normal 2 E* a the ratio
    // 2 (1 - nu) / (2 - nu), independent of the size.
    const double delta = 3e-8, a = std::sqrt(24e-6 * delta), G = s.youngs_modulus_Pa / (2 * (1 + nu));
    const double k_t = pair_tangential_stiffness_N_m(s, b, -delta);
    CHECK(k_t == Approx(8 * a * G / (2 * (2 - nu))).epsilon(1e-13));
    const double k_n = 2 * s.youngs_modulus_Pa / (2 * (1 - nu * nu)) * a;
    CHECK(k_t / k_n == Approx(2 * (1 - nu) / (2 - nu)).epsilon(1e-13));
  }
  s.tangential_spring = false;
  CHECK(pair_tangential_stiffness_N_m(s, b, -1e-8) == 0);
}

// A contact point dragged at a steady v_t under a steady normal force: the spring's force
// grows as k_t v_t t until it reaches mu f_n at t* = mu f_n / (k_t v_t), then slides at mu f_n
// with its stretch held at mu f_n / k_t; a reversal unloads it elastically.
TEST_CASE("the tangential spring sticks, then slides at mu f_n", "[pair]") {
  PairSettings s;
  s.friction_coefficient = 0.4;
  const double f_n = 1e-6, k_t = 2000, v = 1e-3, dt = 1e-8;
  const Eigen::Vector3d dir(0.6, 0, 0.8);
  const double t_star = s.friction_coefficient * f_n / (k_t * v);  // 2e-7 s
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();
  for (int k = 1; k <= 40; ++k) {
    xi += v * dt * dir;
    const TangentialOutcome o = pair_tangential_force(s, f_n, k_t, 0, xi, v * dir);
    xi = o.stretch_m;
    const double t = k * dt;
    const double expected = std::min(k_t * v * t, s.friction_coefficient * f_n);
    CHECK(o.force_on_a_N.norm() == Approx(expected).epsilon(1e-12));
    CHECK((o.force_on_a_N.normalized() + dir).norm() < 1e-12);
    if (std::abs(t - t_star) > 0.5 * dt) CHECK(o.sliding == (t > t_star));
  }
  CHECK(xi.norm() == Approx(s.friction_coefficient * f_n / k_t).epsilon(1e-12));
  // Back the other way by a tenth of the held stretch: elastic, k_t x the stretch left.
  xi -= 0.1 * xi;
  const TangentialOutcome back = pair_tangential_force(s, f_n, k_t, 0, xi, -v * dir);
  CHECK_FALSE(back.sliding);
  CHECK(back.force_on_a_N.norm() == Approx(0.9 * s.friction_coefficient * f_n).epsilon(1e-12));
  // With a dashpot the cap holds the sum, and the stretch is what the cap leaves the spring.
  const TangentialOutcome damped = pair_tangential_force(s, f_n, k_t, 1e-4, xi, v * dir);
  CHECK(damped.sliding);
  CHECK(damped.force_on_a_N.norm() == Approx(s.friction_coefficient * f_n).epsilon(1e-12));
  CHECK((-k_t * damped.stretch_m - 1e-4 * v * dir - damped.force_on_a_N).norm() < 1e-18);
  // Not pressed, or frictionless: nothing, and the spring lets go.
  CHECK(pair_tangential_force(s, 0, k_t, 0, xi, v * dir).stretch_m.norm() == 0);
  s.friction_coefficient = 0;
  CHECK(pair_tangential_force(s, f_n, k_t, 0, xi, v * dir).force_on_a_N.norm() == 0);
}

TEST_CASE("a stretch turns into the new tangent plane, its length kept", "[pair]") {
  const Eigen::Vector3d xi(3e-9, 4e-9, 0), n = Eigen::Vector3d(0.1, 0.2, 1).normalized();
  const Eigen::Vector3d r = rotated_stretch_m(xi, n);
  CHECK(std::abs(r.dot(n)) < 1e-24);
  CHECK(r.norm() == Approx(5e-9).epsilon(1e-14));
  CHECK(rotated_stretch_m(xi, Eigen::Vector3d::UnitZ()) == xi);
}
