#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bubbledem::render {
namespace {
}

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d r = f.cross(up).normalized();
  const Eigen::Vector3d u = r.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -r.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projection_matrix() const {
  const double fy = 1 / std::tan(fov_deg * std::numbers::pi / 360);
  const double aspect = double(width) / height;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = fy / aspect;
  m(1, 1) = fy;
  m(2, 2) = (far_m + near_m) / (near_m - far_m);
  m(2, 3) = 2 * far_m * near_m / (near_m - far_m);
  m(3, 2) = -1;
  return m;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector4d cam = view_matrix() * world.homogeneous();
  const Eigen::Vector4d clip = projection_matrix() * cam;
  const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return {(nx + 1) / 2 * width, (1 - ny) / 2 * height, -cam.z()};
}

Camera orbit_camera(const Eigen::Vector3d& target, double distance_m, double azimuth_deg,
                    double elevation_deg, double fov_deg, int width, int height,
                    double scene_radius_m) {
  const double az = azimuth_deg * std::numbers::pi / 180, el = elevation_deg * std::numbers::pi / 180;
  Camera c;
  c.target = target;
  c.eye = target + distance_m * Eigen::Vector3d(std::sin(az) * std::cos(el),
                                                -std::cos(az) * std::cos(el), std::sin(el));
  // Looking straight down or up: keep +y as the image's up direction.
  c.up = std::abs(std::cos(el)) < 1e-6 ? Eigen::Vector3d(0, 1, 0) : Eigen::Vector3d(0, 0, 1);
  c.fov_deg = fov_deg;
  c.width = width;
  c.height = height;
  c.far_m = c.eye.norm() + std::max(scene_radius_m, target.norm() + scene_radius_m);
  c.near_m = std::max(0.05 * distance_m, c.far_m * 1e-5);
  return c;
}

}  // namespace bubbledem::render
