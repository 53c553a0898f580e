#pragma once
// How a run is looked at: image size, camera placement and what is drawn. Units: pixels,
// degrees, micrometres (as the command line takes them).
#include <Eigen/Core>
#include <optional>

namespace bubbledem::render {

enum class CameraMode { fixed, follow };

struct ViewOptions {
  int width_px = 800, height_px = 600;
  CameraMode mode = CameraMode::fixed;
  double azimuth_deg = 0;     // about +z; 0 looks from -y towards +y (x to the right)
  double elevation_deg = 15;  // above the horizontal
  double fov_deg = 30;        // vertical field of view
  std::optional<double> distance_um;           // camera to target; default fits the view
  std::optional<Eigen::Vector3d> target_um;    // fixed camera only; default frames the run
  bool draw_path = false;
  bool draw_edges = true;
  int supersample = 2;
};

}  // namespace bubbledem::render
