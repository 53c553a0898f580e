#pragma once
// The release offset that gives a wanted collision angle: phi grows with x0 (docs/model.md
// section 5), so bisection on x0 in [0, R_b + R_circ] finds it.
#include <string>

#include "bubbledem/run/trajectory.hpp"

namespace bubbledem {

struct OffsetForAngle {
  double x0_m = 0;
  double angle_deg = 0;  // phi reached at x0_m
  int trajectories = 0;
};

// Checks a wanted collision angle before anything runs: finite and within 0..90 deg (a
// particle settling from above meets the bubble's upper half). Throws InputError naming
// `where` (an option or a study file's key) and the value.
void check_collision_angle_deg(double phi_deg, const std::string& where);

// Finds x0 with |phi(x0) - target| <= m.params.collision_angle_tolerance_deg (or the bracket has
// shrunk below 1 nm). Throws InputError if the target is outside phi(0)..phi(R_b + R_circ).
OffsetForAngle find_offset_for_angle(const Model& m, double target_deg, const SettledStart& start);

}  // namespace bubbledem
