// The capture map over the release plane (capture_map.hpp): rotational symmetry for the
// sphere, and its +x ray against the critical search along the same line.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "bubbledem/run/capture_map.hpp"
#include "bubbledem/run/critical.hpp"

using namespace bubbledem;

namespace {

Params coarse(double tolerance_um, double scan_step_um) {
  Params p;
  p.contact_angle_rad = 55.4 * std::numbers::pi / 180;
  p.critical_tolerance_m = tolerance_um * 1e-6;
  p.critical_scan_step_m = scan_step_um * 1e-6;
  resolve_chemistry(p);
  return p;
}

}  // namespace

TEST_CASE("the sphere's capture map is rotationally symmetric: its area fraction is "
          "(R_c/R_b)^2 within the grid's error",
          "[capture_map]") {
  Params p = coarse(2, 20);
  Shape sphere = make_sphere(100e-6);
  CriticalResult c = find_critical(p, sphere);
  CaptureMapOptions o;
  o.azimuths = 7;  // not a divisor of 90 deg: rays off the axes too
  o.jobs = 2;
  CaptureMap m = compute_capture_map(p, sphere, o);
  REQUIRE(m.rays.size() == 7);
  const double R_b = p.bubble_radius_m, tol = p.critical_tolerance_m;
  for (const auto& r : m.rays) {
    INFO("azimuth " << r.azimuth_rad << " rad");
    REQUIRE(r.outermost_captured_m);
    CHECK(std::abs(*r.outermost_captured_m - c.offset_m) <= tol * (1 + 1e-9));
    CHECK(r.transitions.size() == 1);
  }
  // One grid step at R_c moves (R_c/R_b)^2 by about 2 R_c tol / R_b^2.
  CHECK(std::abs(m.area_fraction - c.capture_probability) <= 2 * c.offset_m * tol / (R_b * R_b));
  CHECK(m.paper_offset_m == c.offset_m);
  CHECK(m.paper_probability == c.capture_probability_outer);
  for (const auto& q : m.rays[3].points)
    if (q.captured) {
      CHECK(q.angle_deg);
      CHECK(q.induction_time_s);  // the map's runs go on to E
    }
}

TEST_CASE("a capture map's +x ray is the critical search's line", "[capture_map]") {
  Params p = coarse(2, 20);
  p.shape = "irregular-e";
  p.posture = 3;
  Shape shape = resolve_shape(p.shape, p.particle_diameter_m);
  CriticalResult c = find_critical(p, shape);
  CaptureMapOptions o;
  o.azimuths = 1;
  CaptureMap m = compute_capture_map(p, shape, o);
  REQUIRE(m.rays[0].transitions.size() == c.transitions.size());
  for (size_t i = 0; i < c.transitions.size(); ++i) {
    CHECK(m.rays[0].transitions[i].bracket_lo_m == c.transitions[i].bracket_lo_m);
    CHECK(m.rays[0].transitions[i].capture_ends == c.transitions[i].capture_ends);
  }
  CHECK(m.area_fraction == c.capture_probability);
}

TEST_CASE("a capture map needs a scan step and sets the release point itself", "[capture_map]") {
  Shape sphere = make_sphere(100e-6);
  CHECK_THROWS_WITH(compute_capture_map(coarse(2, 0), sphere, {}),
                    Catch::Matchers::Contains("critical.scan_step_um"));
  Params p = coarse(2, 20);
  p.x0_m = 10e-6;
  CHECK_THROWS_WITH(compute_capture_map(p, sphere, {}), Catch::Matchers::Contains("release.x0_um"));
}
