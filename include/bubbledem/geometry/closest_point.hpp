#pragma once
// The point of a triangle closest to a given point (Ericson, Real-Time Collision Detection,
// section 5.1.5): the gap queries' exact reference and the SEI's smallest-gap points.
#include <Eigen/Core>

namespace bubbledem::geometry {

Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                    const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace bubbledem::geometry
