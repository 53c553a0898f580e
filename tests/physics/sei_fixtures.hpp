#pragma once
// Shared by the SEI tests: Table 2's constants at theta = 55.4 deg as plate laws, the
// paper's bubble (R_b = 500 um) and the default edge radius r_e = 2 um.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <sstream>
#include <string>

#include "physics/gap_query.hpp"
#include "physics/sei.hpp"
#include "bubbledem/shape.hpp"

namespace sei_test {

constexpr double R_b = 500e-6, r_e = 2e-6;

inline bubbledem::SeiLaws table2_laws() {
  bubbledem::SeiLaws l;
  l.A_J = 8.75e-21;
  l.K_J = 2.62e-19;
  l.kappa_1_m = 1 / 96e-9;
  l.psi_p_V = -25.2e-3;
  l.psi_b_V = -45e-3;
  return l;
}

// The rotation that points the body direction `down` along world -z.
inline Eigen::Quaterniond pointing_down(const Eigen::Vector3d& down) {
  return Eigen::Quaterniond::FromTwoVectors(down.normalized(), Eigen::Vector3d(0, 0, -1));
}

// The cube's first vertex, and the outward normal of its first triangle, in the body frame.
inline Eigen::Vector3d a_vertex(const bubbledem::Shape& s) { return s.vertices_m[s.triangles[0][0]]; }
inline Eigen::Vector3d a_face_normal(const bubbledem::Shape& s) {
  const auto& t = s.triangles[0];
  const auto &a = s.vertices_m[t[0]], &b = s.vertices_m[t[1]], &c = s.vertices_m[t[2]];
  return (b - a).cross(c - a).normalized();
}

// The centre of mass straight above the bubble with the rounded hull at gap h (checked
// with Bullet's GJK on the hull with margin r_e).
inline Eigen::Vector3d centre_at_gap(const bubbledem::Shape& s, const Eigen::Quaterniond& q, double h,
                                     double edge_radius = r_e) {
  double support = 0;  // the hull's extent below its centre along world -z
  for (const auto& v : s.vertices_m) support = std::max(support, -(q * v).z());
  Eigen::Vector3d x(0, 0, R_b + h + edge_radius + support);
  auto collision = bubbledem::make_collision_shape(s, edge_radius);
  bubbledem::GapQuery query(*collision, R_b);
  bubbledem::Gap g = query(btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(x.x(), x.y(), x.z())));
  CHECK(g.h_m == Catch::Detail::Approx(h).epsilon(1e-6));
  return x;
}

// The --set text of a release orientation.
inline std::string quat_setting(const Eigen::Quaterniond& q) {
  std::ostringstream s;
  s.precision(17);
  s << "release.orientation_quat=[" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
    << "]";
  return s.str();
}

}  // namespace sei_test
