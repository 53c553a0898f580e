#pragma once
// A pinhole camera in world coordinates (metres). The renderer and the tests share this
// convention: image x to the right, image y down, vertical field of view `fov_deg`.
#include <Eigen/Core>

namespace bubbledem::render {

struct Camera {
  Eigen::Vector3d eye{0, -1e-3, 0};
  Eigen::Vector3d target{0, 0, 0};
  Eigen::Vector3d up{0, 0, 1};
  double fov_deg = 30;  // vertical
  int width = 800, height = 600;
  double near_m = 1e-5, far_m = 1e-2;

  // World -> camera (right-handed, looking down -z), as a 4x4 matrix.
  Eigen::Matrix4d view_matrix() const;
  // Camera -> clip (OpenGL convention).
  Eigen::Matrix4d projection_matrix() const;
  // Pixel coordinates (x right, y down, pixel centres at +0.5) of a world point; z of the
  // result is the distance along the viewing direction (negative: behind the camera).
  Eigen::Vector3d project(const Eigen::Vector3d& world) const;
};

// A camera at `distance_m` from `target`, in the direction given by azimuth (about +z,
// 0 = on the -y side, looking towards +y, so +x is to the right) and elevation (above the
// x-y plane), both in degrees; near and far planes chosen to hold `scene_radius_m` about
// the origin and the target.
Camera orbit_camera(const Eigen::Vector3d& target, double distance_m, double azimuth_deg,
                    double elevation_deg, double fov_deg, int width, int height,
                    double scene_radius_m);

}  // namespace bubbledem::render
