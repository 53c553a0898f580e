#pragma once
// Particle orientations at release ("postures"), docs/model.md section 6.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace bubbledem::geometry {

// The default 12 postures. Each quaternion maps the body (principal) frame to the world frame.
// Order: for body axis x, y, z; for sense +, -; for twist about world z 0 deg, 90 deg:
//   0 +x/0   1 +x/90   2 -x/0   3 -x/90   4 +y/0   5 +y/90
//   6 -y/0   7 -y/90   8 +z/0   9 +z/90  10 -z/0  11 -z/90
// where "+x" means the body's +x axis points down (world -z).
std::vector<Eigen::Quaterniond> default_postures();

// The body axis ("+x", "-x", "+y", "-y", "+z", "-z") that q maps closest to world -z.
std::string down_axis(const Eigen::Quaterniond& q);

// Twist about world z (degrees, in (-180, 180]) of posture `index` of default_postures().
double default_posture_twist_deg(int index);

}  // namespace bubbledem::geometry
