// The liquid's inertia on the particle (physics/flow_inertia.hpp, docs/flow.md "Forces in a
// flow"): the convective acceleration (u . grad) u of every analytic field against finite
// differences and the potential flow's closed forms, the switches' defaults, and the added
// mass in the implicit step against the closed form of a sphere accelerating with m + m_f / 2.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "bubbledem/config.hpp"
#include "bubbledem/physics/flow_fields.hpp"
#include "bubbledem/physics/model.hpp"
#include "bubbledem/physics/step.hpp"
#include "bubbledem/shape.hpp"

using namespace bubbledem;
using Eigen::Vector3d;
using Kind = AnalyticFlow::Kind;

namespace {

const double kU = 0.2, kRb = 5e-4;  // SI

Vector3d velocity(const AnalyticFlow& f, const Vector3d& x) {
  return liquid_motion(f, kU, kRb, x).velocity_m_s;
}

// (u . grad) u with grad u from central differences of the Cartesian velocity.
Vector3d finite_difference_acceleration(const AnalyticFlow& f, const Vector3d& x) {
  const double h = 1e-6 * kRb;
  Eigen::Matrix3d g;
  for (int j = 0; j < 3; ++j) {
    Vector3d d = Vector3d::Zero();
    d(j) = h;
    g.col(j) = (velocity(f, x + d) - velocity(f, x - d)) / (2 * h);
  }
  return g * velocity(f, x);
}

std::vector<Vector3d> probe_points() {
  std::vector<Vector3d> pts;
  for (double r : {1.0, 1.05, 1.5, 3.0})
    for (double theta_deg : {5.0, 40.0, 90.0, 130.0, 175.0})
      for (double phi : {0.3, 2.0}) {
        const double t = theta_deg * std::numbers::pi / 180;
        pts.push_back(r * kRb * Vector3d(std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi),
                                         std::cos(t)));
      }
  return pts;
}

}  // namespace

TEST_CASE("flow inertia: Du/Dt of every analytic field is (u . grad) u of its velocity",
          "[flow][flow_inertia]") {
  const double scale = kU * kU / kRb;  // 80 m/s^2
  for (Kind k : {Kind::stokes, Kind::hadamard, Kind::potential}) {
    AnalyticFlow f(k);
    for (const Vector3d& x : probe_points()) {
      // on r = 1 the central difference reaches inside the bubble, where the formula for the
      // field still holds (the closed forms are defined for any r > 0)
      const Vector3d a = liquid_motion(f, kU, kRb, x).acceleration_m_s2;
      INFO(f.name() << " at " << x.transpose() / kRb << ": " << a.transpose());
      CHECK((a - finite_difference_acceleration(f, x)).norm() < 1e-6 * scale);
    }
  }
}

TEST_CASE("flow inertia: the potential flow's acceleration is grad(|u|^2 / 2), and on its axis "
          "3 (1 - r^-3) r^-4 U^2/R_b outwards", "[flow][flow_inertia]") {
  AnalyticFlow f(Kind::potential);
  const double h = 1e-6 * kRb;
  for (const Vector3d& x : probe_points()) {
    Vector3d grad;
    for (int j = 0; j < 3; ++j) {
      Vector3d d = Vector3d::Zero();
      d(j) = h;
      grad(j) = (velocity(f, x + d).squaredNorm() - velocity(f, x - d).squaredNorm()) / (4 * h);
    }
    CHECK((liquid_motion(f, kU, kRb, x).acceleration_m_s2 - grad).norm() < 1e-6 * kU * kU / kRb);
  }
  // upstream on the axis u_r = -(1 - r^-3): the liquid decelerates towards the stagnation point
  for (double r : {1.0, 1.2, 2.0, 5.0}) {
    const Vector3d a = liquid_motion(f, kU, kRb, Vector3d(0, 0, r * kRb)).acceleration_m_s2;
    CHECK(a.z() == Approx(3 * (1 - std::pow(r, -3)) * std::pow(r, -4) * kU * kU / kRb).margin(1e-12));
    CHECK(a.head<2>().norm() < 1e-12);
  }
}

TEST_CASE("flow inertia: the switches are on in a flow and off under quiescent unless given",
          "[flow][flow_inertia]") {
  for (Force f : {Force::fluid_acceleration, Force::added_mass}) {
    Params p;
    CHECK_FALSE(p.on(f));
    p.flow_model = FlowModel::potential;
    CHECK(p.on(f));
    set_key(p, std::string("forces.") + force_name(f), false, {"test"});
    CHECK_FALSE(p.on(f));
    Params q;
    set_key(q, std::string("forces.") + force_name(f), true, {"test"});
    CHECK(q.on(f));  // given: it holds under quiescent too
  }
  Params p;
  const double R = 50e-6, m_f = 4.0 / 3 * std::numbers::pi * R * R * R * p.liquid_density_kg_m3;
  CHECK(derive(p, R).added_mass_kg == 0);
  p.flow_model = FlowModel::stokes;
  CHECK(derive(p, R).fluid_mass_kg == Approx(m_f).epsilon(1e-14));
  CHECK(derive(p, R).added_mass_kg == Approx(0.5 * m_f).epsilon(1e-14));
}

TEST_CASE("flow inertia: with the added mass a sphere set moving by gravity follows "
          "v(t) = v_t (1 - exp(-t/tau')), tau' = (m + m_f/2) / 6 pi mu R",
          "[flow][flow_inertia]") {
  // In quiescent liquid with forces.added_mass given, (m + m_f/2) dv/dt = (m - m_f) g - 6 pi mu
  // R v. This is also a uniformly accelerating liquid (acceleration g) seen from its own frame,
  // the closed form of a sphere of mass m + m_f/2 released at rest in it. Far from the bubble
  // (released 3 R_b above its centre), fixed steps of 1 us against tau' ~ 2 ms.
  for (bool added : {true, false}) {
    Params p;
    set_key(p, "forces.added_mass", added, {"test"});
    p.mode = StepMode::fixed;
    p.fixed_dt_s = 1e-6;
    const double d = 100e-6, R = d / 2;
    const Model m = compile(p, make_sphere(d));
    const double V = 4.0 / 3 * std::numbers::pi * R * R * R;
    const double m_p = V * p.particle_density_kg_m3, m_f = V * p.liquid_density_kg_m3;
    const double c = 6 * std::numbers::pi * p.viscosity_Pa_s * R;
    const double tau = (m_p + (added ? 0.5 * m_f : 0)) / c;
    const double v_t = (m_p - m_f) * p.gravity_m_s2 / c;
    State s = initial_state(m, Vector3d(0, 0, 3 * p.bubble_radius_m));
    for (double t_check : {0.5e-3, 1e-3, 2e-3, 4e-3}) {
      while (s.t_s < t_check - 1e-12) step(m, s);
      const double v = -s.v_m_s.z(), expected = v_t * (1 - std::exp(-s.t_s / tau));
      INFO((added ? "added mass" : "without") << ", t = " << s.t_s << " s: v " << v
                                               << ", closed form " << expected);
      CHECK(v == Approx(expected).epsilon(1e-4));
      if (added) {  // its column: C_A m_f (0 - dv/dt) . n, n = +z above the bubble
        const double dv_dt = -v_t / tau * std::exp(-s.t_s / tau);
        CHECK(s.normal_N[static_cast<int>(Force::added_mass)] ==
              Approx(-0.5 * m_f * dv_dt).epsilon(2e-3));
      }
    }
  }
}
