// A swarm against closed forms and against simulate (docs/swarm.md, "Validation"): a swarm of
// one is simulate to the bit; mirror-image particles stay mirror images; a head-on collision
// rebounds with the restitution of the linear spring-dashpot (e) and, elastic, of Hertz (1);
// particles that slide to the bubble's lower pole pile up at rest, their forces balanced.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "bubbledem/config.hpp"
#include "bubbledem/io/run_writer.hpp"
#include "bubbledem/run/swarm.hpp"
#include "bubbledem/run/trajectory.hpp"

using namespace bubbledem;

namespace {

Params resolved(Params p) {
  validate(p);
  resolve_chemistry(p);
  return p;
}

nlohmann::json without_wall_time(nlohmann::json j) {
  j.erase("wall_time_s");
  return j;
}

void check_alone_is_simulate(Params p, const std::string& shape_name) {
  set_key(p, "shape.name", shape_name, {"test", 0, ""});
  p = resolved(p);
  const Shape shape = resolve_shape(p.shape, p.particle_diameter_m);
  const TrajectoryResult ref = run_trajectory(p, shape);
  SwarmSettings s;
  s.count = 1;
  s.positions_m = {{p.x0_m, p.y0_m, p.release_height_bubble_radii * p.bubble_radius_m}};
  const SwarmResult r = run_swarm(p, s);
  REQUIRE(r.particles.size() == 1);
  const TrajectoryResult& got = r.particles[0].result;
  INFO(shape_name << ": " << end_reason_name(ref.end_reason) << " after " << ref.steps << " steps");
  CHECK(got.steps == ref.steps);
  CHECK(io::trajectory_csv(got) == io::trajectory_csv(ref));
  CHECK(without_wall_time(io::trajectory_summary(got)) == without_wall_time(io::trajectory_summary(ref)));
}

// Two spheres far above the bubble, every force off but their contact (no lubrication, a
// 10 N/m spring), 10 um apart along x, each approaching the other at 0.05 m/s.
struct Collision {
  Params p;
  SwarmSettings s;
  double R_m = 0, gap_m = 10e-6, z_m = 0;
};

Collision two_spheres() {
  Collision c;
  for (auto& on : c.p.forces_on) on = false;
  c.p.max_time_s = 0.004;
  c.p = resolved(c.p);
  c.s.count = 2;
  c.s.pair.lubrication = false;
  c.s.pair.stiffness_N_m = 10;
  c.z_m = 4 * c.p.bubble_radius_m;
  c.R_m = c.p.particle_diameter_m / 2;
  c.s.positions_m = {{-c.R_m - c.gap_m / 2, 0, c.z_m}, {c.R_m + c.gap_m / 2, 0, c.z_m}};
  c.s.velocities_m_s = {{0.05, 0, 0}, {-0.05, 0, 0}};
  return c;
}

// Head-on, frictionless.
SwarmResult head_on(PairContactModel model, double restitution, double steps_per_contact) {
  Collision c = two_spheres();
  c.s.pair.contact = model;
  c.s.pair.restitution = restitution;
  c.s.pair.friction_coefficient = 0;
  c.s.pair.steps_per_contact = steps_per_contact;
  c.s.pair.youngs_modulus_Pa = 1e7;
  return run_swarm(c.p, c.s);
}

// Oblique: b also moves at -w/2 along y and a at +w/2 (no spin), elastic (e = 1, no
// dashpot), friction mu, at 400 steps per contact period. Offset along y so that their
// centres are level at the middle of the contact: the line of centres then turns from -theta
// to +theta and the normal force's y impulse cancels (level at first touch, it would be
// 2 m* v_n theta, 20 % of w = 0.02 m/s).
SwarmResult oblique(double w_m_s, double mu, bool spring, double ratio,
                    PairContactModel model = PairContactModel::linear) {
  Collision c = two_spheres();
  c.s.pair.contact = model;
  c.s.pair.youngs_modulus_Pa = 1e7;
  c.s.pair.restitution = 1;
  c.s.pair.friction_coefficient = mu;
  c.s.pair.tangential_spring = spring;
  c.s.pair.tangential_stiffness_ratio = ratio;
  c.s.pair.steps_per_contact = 400;
  const double m_star = c.p.particle_density_kg_m3 * std::numbers::pi / 6 * std::pow(2 * c.R_m, 3) / 2;
  // The contact's duration: pi sqrt(m*/k) (linear); Hertz's 2.868 (m*^2 / (R* E*^2 v))^(1/5).
  const double e_star = c.s.pair.youngs_modulus_Pa / (2 * (1 - std::pow(c.s.pair.poisson_ratio, 2)));
  const double duration =
      model == PairContactModel::linear
          ? std::numbers::pi * std::sqrt(m_star / c.s.pair.stiffness_N_m)
          : 2.868 * std::pow(m_star * m_star / (c.R_m / 2 * e_star * e_star * 0.1), 0.2);
  const double t_mid = c.gap_m / 0.1 + duration / 2;
  const double dy = w_m_s * t_mid;  // b's y above a's at release
  c.s.positions_m[0].y() = -dy / 2;
  c.s.positions_m[1].y() = dy / 2;
  c.s.velocities_m_s = {{0.05, w_m_s / 2, 0}, {-0.05, -w_m_s / 2, 0}};
  return run_swarm(c.p, c.s);
}

// After the collision: the tangential (y) velocity of a's contact point relative to b's,
// (v_a - v_b)_y + R (omega_a + omega_b)_z (a's contact arm +R x, b's -R x).
double tangential_point_speed(const SwarmResult& r) {
  const Sample &a = r.particles[0].result.samples.back(), &b = r.particles[1].result.samples.back();
  const double R = r.base.particle_diameter_m / 2;
  return a.v.y() - b.v.y() + R * (a.omega.z() + b.omega.z());
}

double separation_speed(const SwarmResult& r) {
  return r.particles[1].result.samples.back().v.x() - r.particles[0].result.samples.back().v.x();
}

}  // namespace

TEST_CASE("a swarm of one particle is simulate to the bit", "[swarm]") {
  Params p;
  p.x0_m = 60e-6;
  check_alone_is_simulate(p, "sphere");
  p.x0_m = 20e-6;
  check_alone_is_simulate(p, "irregular-a");
  p.flow_model = FlowModel::stokes;
  p.rise_velocity_m_s = 0.1;
  check_alone_is_simulate(p, "sphere");
}

// The step's error in e is first order in the step over the contact's period.
TEST_CASE("a head-on collision rebounds with the spring-dashpot's restitution", "[swarm]") {
  for (double e : {0.3, 0.8}) {
    const SwarmResult coarse = head_on(PairContactModel::linear, e, 20);
    const SwarmResult fine = head_on(PairContactModel::linear, e, 400);
    INFO("e = " << e << ": separation " << separation_speed(coarse) << " m/s at 20 steps per "
                << "contact, " << separation_speed(fine) << " at 400; deepest overlap "
                << fine.max_overlap_fraction << " R*");
    CHECK(separation_speed(coarse) == Approx(e * 0.1).epsilon(0.08));
    CHECK(separation_speed(fine) == Approx(e * 0.1).epsilon(0.005));
    CHECK(std::abs(separation_speed(fine) - e * 0.1) < 0.1 * std::abs(separation_speed(coarse) - e * 0.1));
  }
  const SwarmResult elastic = head_on(PairContactModel::hertz, 1, 400);
  INFO("Hertz, e = 1: separation " << separation_speed(elastic) << " m/s");
  CHECK(separation_speed(elastic) == Approx(0.1).epsilon(0.005));
}

TEST_CASE("mirror-image particles stay mirror images", "[swarm]") {
  Params p;
  p.max_time_s = 0.3;
  p = resolved(p);
  SwarmSettings s;
  s.count = 2;
  const double z = p.release_height_bubble_radii * p.bubble_radius_m;
  s.positions_m = {{-150e-6, 0, z}, {150e-6, 0, z}};
  const SwarmResult r = run_swarm(p, s);
  const auto& a = r.particles[0].result.samples;
  const auto& b = r.particles[1].result.samples;
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    const Eigen::Vector3d mirrored(-b[k].x.x(), b[k].x.y(), b[k].x.z());
    worst = std::max(worst, (a[k].x - mirrored).norm());
  }
  INFO("largest mirror mismatch " << worst << " m over " << a.size() << " samples");
  CHECK(worst < 1e-12);
  CHECK(r.particles[0].result.captured);
}

TEST_CASE("a swarm refuses what it cannot run, naming it", "[swarm]") {
  Params p = resolved(Params{});
  SwarmSettings s;
  CHECK_THROWS_WITH(run_swarm(p, s), Catch::Contains("count"));
  s.count = 2;
  const double z = 3 * p.bubble_radius_m;
  s.positions_m = {{0, 0, z}, {30e-6, 0, z}};
  CHECK_THROWS_WITH(run_swarm(p, s), Catch::Contains("particles 0 and 1 overlap"));
  s.positions_m = {{0, 0, z}};
  CHECK_THROWS_WITH(run_swarm(p, s), Catch::Contains("1 positions for count = 2"));
  s.positions_m.clear();
  s.count = 500;
  s.cloud_radius_m = 100e-6;
  s.cloud_height_m = 100e-6;
  CHECK_THROWS_WITH(run_swarm(p, s), Catch::Contains("cannot hold 500 particles"));
  s.count = 1;
  s.cloud_radius_m = 20 * p.bubble_radius_m;
  s.cloud_height_m = 0;
  CHECK_THROWS_WITH(run_swarm(p, s), Catch::Contains("larger than the domain"));
}

// Four spheres released around the axis land, rupture their films, slide down to the lower
// pole and press into each other there: a square pile at rest, every force balanced.
TEST_CASE("a pile on the bubble's lower hemisphere comes to static equilibrium", "[swarm]") {
  Params p;
  p.rest_speed_m_s = 1e-9;  // well below the default 1 um/s: rest means at rest
  p.max_time_s = 5;
  p = resolved(p);
  SwarmSettings s;
  s.count = 4;
  const double z = p.release_height_bubble_radii * p.bubble_radius_m;
  s.positions_m = {{150e-6, 0, z}, {-150e-6, 0, z}, {0, 150e-6, z}, {0, -150e-6, z}};
  const SwarmResult r = run_swarm(p, s);
  const double R = p.particle_diameter_m / 2;
  const double weight = 4.0 / 3 * std::numbers::pi * R * R * R *
                        (p.particle_density_kg_m3 - p.liquid_density_kg_m3) * p.gravity_m_s2;
  CHECK(r.series.back().contacts == 4);  // each touches its two neighbours
  CHECK(r.max_overlap_fraction < 1e-3);
  for (const SwarmParticle& q : r.particles) {
    const Sample& end = q.result.samples.back();
    INFO("particle " << q.id << ": " << end_reason_name(q.result.end_reason) << " at t = " << end.t_s
                     << " s, z = " << end.x.z() << " m, residual " << q.residual_force_N / weight
                     << " of its weight");
    CHECK(q.result.end_reason == EndReason::rest);
    CHECK(q.result.captured);
    CHECK(end.x.z() < -0.9 * p.bubble_radius_m);  // at the bottom
    CHECK(q.residual_force_N < 1e-6 * weight);
  }
}

// Oblique elastic impacts of two equal spheres against the closed forms of linear springs
// (Maw, Barber & Fawcett 1976; Walton 1993). The contact point's tangential motion has the
// effective mass 2 m*/7 (rotation included): with k_t = 2/7 k_n it oscillates at the normal
// contact's frequency, the ratio of tangential to normal force stays (2/7) w / v_n, and below
// mu the contact sticks throughout and leaves with its tangential velocity reversed. In gross
// slip the tangential impulse is mu x the normal one, 2 m* v_n: the contact point slows by
// 7 mu v_n (v_n = 0.1 m/s, the approach speed). (For other k_t the force ratio grows without
// bound as the normal force vanishes: the contact slips at the end, no simple closed form.)
TEST_CASE("oblique impacts: the tangential spring's stick reverses, slip loses mu's impulse", "[swarm]") {
  const double w = 0.02;  // stick: (2/7) w / v_n = 0.057 < mu = 0.5
  const double reversed = tangential_point_speed(oblique(w, 0.5, true, 2.0 / 7));
  const double no_spring = tangential_point_speed(oblique(w, 0.5, false, 2.0 / 7));
  const double w_slip = 0.2, mu_slip = 0.05;  // slips from the start: (2/7) w > mu v_n
  const double slip = tangential_point_speed(oblique(w_slip, mu_slip, true, 2.0 / 7));
  INFO("stick, k_t = 2/7 k_n: " << reversed << " m/s (closed form " << -w << "); no spring: "
       << no_spring << "; slip: " << slip << " (" << w_slip - 7 * mu_slip * 0.1 << ")");
  CHECK(reversed == Approx(-w).epsilon(0.002));
  CHECK(slip == Approx(w_slip - 7 * mu_slip * 0.1).epsilon(0.002));
  // Without the spring an elastic contact (no dashpot to regularize with) has no friction.
  CHECK(no_spring == Approx(w).epsilon(0.001));
  // Hertz with Mindlin's spring slips from the start too (its force ratio at first touch is
  // 6 G*/E* x w / v_n = 2.6 > mu); the slip's loss does not depend on the normal law.
  const double hertz_slip =
      tangential_point_speed(oblique(w_slip, mu_slip, true, 2.0 / 7, PairContactModel::hertz));
  INFO("Hertz-Mindlin slip: " << hertz_slip);
  CHECK(hertz_slip == Approx(w_slip - 7 * mu_slip * 0.1).epsilon(0.002));
}
