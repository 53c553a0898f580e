// The regularized Stokeslet and its wall image system (stokeslet_kernels.hpp).
#include "physics/hydro/stokeslet_kernels.hpp"

#include <cmath>

namespace bubbledem::hydro {

Eigen::Matrix3d regularized_stokeslet(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double eps) {
  const Eigen::Vector3d r = x - y;
  const double r2 = r.squaredNorm(), e2 = eps * eps;
  const double inv_r3 = 1 / ((r2 + e2) * std::sqrt(r2 + e2));
  return ((r2 + 2 * e2) * Eigen::Matrix3d::Identity() + r * r.transpose()) * inv_r3;
}

namespace {

// The image system's terms beyond the image Stokeslet, for the image displacement xh = x - y*
// and the source's height h.
Eigen::Matrix3d image_terms(const Eigen::Vector3d& xh, double h, double eps) {
  const double r2 = xh.squaredNorm(), e2 = eps * eps;
  const double inv_r = 1 / std::sqrt(r2 + e2);
  const double inv_r3 = inv_r * inv_r * inv_r, inv_r5 = inv_r3 * inv_r * inv_r;
  const Eigen::Vector3d d(1, 1, -1);
  const Eigen::Vector3d xd = xh.cwiseProduct(d);  // x^_j D_jj
  const Eigen::Matrix3d dm = d.asDiagonal();
  Eigen::Matrix3d k = 2 * h * h * (dm * inv_r3 - 3 * inv_r5 * xh * xd.transpose() - 3 * e2 * inv_r5 * dm);
  Eigen::Matrix3d doublet = -dm * xh.z() * inv_r3 + 3 * xh.z() * inv_r5 * xh * xd.transpose();
  doublet.row(2) += (r2 + 4 * e2) * inv_r5 * xd.transpose();
  doublet.col(2) += inv_r3 * xh;
  k += 2 * h * doublet;
  Eigen::Matrix3d rotlet = -xh.z() * Eigen::Matrix3d::Identity();
  rotlet.row(2) += xh.transpose();
  return k - 6 * h * e2 * inv_r5 * rotlet;
}

}  // namespace

Eigen::Matrix3d regularized_blakelet(const Eigen::Vector3d& x, const Eigen::Vector3d& y, double eps) {
  const Eigen::Vector3d image(y.x(), y.y(), -y.z());
  return regularized_stokeslet(x, y, eps) - regularized_stokeslet(x, image, eps) +
         image_terms(x - image, y.z(), eps);
}

}  // namespace bubbledem::hydro
