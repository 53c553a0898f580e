// Principal axes: eigenvectors of the symmetric inertia tensor (Eigen's SelfAdjointEigenSolver,
// which returns eigenvalues in ascending order), with deterministic signs.
#include "bubbledem/geometry/principal_frame.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace bubbledem::geometry {
namespace {

// +1 or -1: towards the side the points reach farther; ties go to a positive largest component.
double axis_sign(const Eigen::Vector3d& axis, const std::vector<Eigen::Vector3d>& points) {
  double hi = 0, lo = 0;
  for (const auto& p : points) hi = std::max(hi, p.dot(axis)), lo = std::min(lo, p.dot(axis));
  const double imbalance = hi + lo;
  if (std::abs(imbalance) > 1e-9 * (hi - lo)) return imbalance > 0 ? 1.0 : -1.0;
  Eigen::Index k;
  axis.cwiseAbs().maxCoeff(&k);
  return axis[k] >= 0 ? 1.0 : -1.0;
}

}  // namespace

PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia,
                               const std::vector<Eigen::Vector3d>& points_about_centroid) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  PrincipalFrame frame;
  frame.moments = solver.eigenvalues();
  const Eigen::Matrix3d v = solver.eigenvectors();
  for (int i = 0; i < 2; ++i)
    frame.axes.col(i) = axis_sign(v.col(i), points_about_centroid) * v.col(i).normalized();
  frame.axes.col(2) = frame.axes.col(0).cross(frame.axes.col(1)).normalized();
  return frame;
}

}  // namespace bubbledem::geometry
