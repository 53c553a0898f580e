// Principal axes: eigenvectors of the symmetric inertia tensor (Eigen's SelfAdjointEigenSolver,
// which returns eigenvalues in ascending order), with deterministic signs.
#include "geometry/principal_frame.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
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

// When the tensor is already diagonal (an axis-aligned box, a cube), the eigenvectors of
// repeated moments are arbitrary: keep the input axes instead, ordered by ascending moment.
bool already_diagonal(const Eigen::Matrix3d& inertia) {
  const double off = std::abs(inertia(0, 1)) + std::abs(inertia(0, 2)) + std::abs(inertia(1, 2));
  return off <= 1e-12 * inertia.trace();
}

Eigen::Matrix3d sorted_input_axes(const Eigen::Vector3d& moments) {
  std::array<int, 3> order = {0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return moments[a] < moments[b]; });
  Eigen::Matrix3d axes;
  for (int i = 0; i < 3; ++i) axes.col(i) = Eigen::Vector3d::Unit(order[i]);
  return axes;
}

}  // namespace

PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia,
                               const std::vector<Eigen::Vector3d>& points_about_centroid) {
  Eigen::Matrix3d v;
  PrincipalFrame frame;
  if (already_diagonal(inertia)) {
    v = sorted_input_axes(inertia.diagonal());
    frame.moments = v.transpose() * inertia.diagonal();  // the diagonal, permuted
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
    frame.moments = solver.eigenvalues();
    v = solver.eigenvectors();
  }
  for (int i = 0; i < 2; ++i)
    frame.axes.col(i) = axis_sign(v.col(i), points_about_centroid) * v.col(i).normalized();
  frame.axes.col(2) = frame.axes.col(0).cross(frame.axes.col(1)).normalized();
  return frame;
}

}  // namespace bubbledem::geometry
