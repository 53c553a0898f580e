// The critical-offset search (docs/model.md section 6) on the sphere, with a coarse grid to keep
// the test fast: it converges, its ends differ in outcome, P_c = (R_c/R_b)^2.
#include <catch2/catch.hpp>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/run/critical.hpp"

using namespace bubbledem;

namespace {

Params sphere_params(double tolerance_um) {
  Params p;
  p.contact_angle_rad = 55.4 * std::numbers::pi / 180;
  p.critical_tolerance_m = tolerance_um * 1e-6;
  resolve_chemistry(p);
  return p;
}

bool captured_at(Params p, const Shape& shape, double x0_m) {
  p.x0_m = x0_m;
  p.stop_at = StopAt::rupture;
  return run_trajectory(p, shape).captured;
}

}  // namespace

TEST_CASE("critical search on the sphere converges to a bracket whose ends differ", "[critical]") {
  Params p = sphere_params(2);
  Shape sphere = make_sphere(p.particle_diameter_m);
  CriticalResult c = find_critical(p, sphere);
  CHECK(c.bracket_hi_m - c.bracket_lo_m <= p.critical_tolerance_m * (1 + 1e-9));
  CHECK(c.bracket_hi_m > c.bracket_lo_m);
  CHECK(c.offset_m == c.bracket_lo_m);
  CHECK(captured_at(p, sphere, c.bracket_lo_m));
  CHECK_FALSE(captured_at(p, sphere, c.bracket_hi_m));
  double ratio = c.offset_m / p.bubble_radius_m;
  CHECK(c.capture_probability == Approx(ratio * ratio).epsilon(1e-12));
  CHECK(c.offset_m > 0.2 * p.bubble_radius_m);
  CHECK(c.offset_m < p.bubble_radius_m);
  CHECK(c.angle_deg > 0);
  REQUIRE(c.induction_time_s);
  CHECK(*c.induction_time_s > 0);
  CHECK(c.at_critical.captured);
  CHECK(c.trajectories >= 3);
}

TEST_CASE("without a scan, a critical search started from a guess lands on the same grid bracket",
          "[critical]") {
  Params p = sphere_params(2);
  p.critical_scan_step_m = 0;  // the guess is used only by the single bisection
  Shape sphere = make_sphere(p.particle_diameter_m);
  CriticalResult full = find_critical(p, sphere);
  CriticalResult near = find_critical(p, sphere, {full.offset_m + 13e-6, RerunTo::stable_tpcl});
  CHECK(near.offset_m == full.offset_m);
  CHECK(near.angle_deg == full.angle_deg);
  CHECK(near.trajectories < full.trajectories);
}

TEST_CASE("a bracket whose ends do not differ because runs ended undecided is an error that says so",
          "[critical]") {
  Params p = sphere_params(20);
  p.max_time_s = 0.02;  // nothing reaches the bubble: not captured at either end
  Shape sphere = make_sphere(p.particle_diameter_m);
  CHECK_THROWS_WITH(find_critical(p, sphere),
                    Catch::Matchers::Contains("do not differ") &&
                        Catch::Matchers::Contains("not captured at 0 um (run ended: time_limit)"));
}

TEST_CASE("a particle that passes the bubble even head-on is never captured: R_c = 0, P_cap = 0",
          "[critical]") {
  Params p = sphere_params(20);
  p.hydrophobic_constant_J = 0;
  // A strong double-layer barrier (both surfaces at -150 mV) holds every film open.
  p.particle_potential_V = -150e-3;
  p.bubble_potential_V = -150e-3;
  Shape sphere = make_sphere(p.particle_diameter_m);
  CriticalResult c = find_critical(p, sphere);
  CHECK(c.outcome == CriticalOutcome::never_captured);
  CHECK(c.offset_m == 0);
  CHECK(c.capture_probability == 0);
  CHECK(!c.induction_time_s);
}

TEST_CASE("Verrelli's correlation follows docs/model.md section 6", "[critical]") {
  // Sphere (f = 0): (73.8/12.52)^2 + (40/3.11)^2 ms.
  double a = 73.8 / 12.52, b = 40 / 3.11;
  CHECK(verrelli_induction_time_s(12.52e-3, 40, false) == Approx((a * a + b * b) * 1e-3));
  CHECK(verrelli_induction_time_s(12.52e-3, 40, true) == Approx(0.0792 * (a * a + b * b) * 1e-3));
}
