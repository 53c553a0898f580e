#pragma once
// Principal axes of an inertia tensor, in a deterministic right-handed order.
#include <Eigen/Core>
#include <vector>

namespace bubbledem::geometry {

struct PrincipalFrame {
  Eigen::Vector3d moments;  // ascending: moments(0) <= moments(1) <= moments(2)
  Eigen::Matrix3d axes;     // columns: unit principal axes, det = +1
};

// Eigen-decomposition of a symmetric inertia tensor (about the centroid). Axis order: ascending
// moments. A tensor that is already diagonal keeps the input axes (sorted), since the
// eigenvectors of repeated moments (a cube, a square prism) are otherwise arbitrary. Signs: axes 0 and 1 point to the side where the points (taken about the centroid)
// reach farther; when both sides reach equally far (a symmetric body), the axis's largest
// component is made positive. Axis 2 = axis 0 x axis 1, so the frame is right-handed.
PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia,
                               const std::vector<Eigen::Vector3d>& points_about_centroid);

}  // namespace bubbledem::geometry
