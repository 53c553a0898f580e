#pragma once
// The particle's pose between samples: linear in position, spherical-linear in orientation.
#include <Eigen/Geometry>

#include "bubbledem/render/run_data.hpp"

namespace bubbledem::render {

struct Pose {
  double t_s = 0;
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  double alpha_deg = 0;
  bool attached = false;
  int stage = 1;
};

// The pose at time t (clamped to the run's time span). Attachment and stage are those of the
// last sample at or before t.
Pose pose_at(const RunData& run, double t_s);

// The centre-of-mass path from the first sample up to time t (the last point is pose_at(t).x).
std::vector<Eigen::Vector3d> path_until(const RunData& run, double t_s);

}  // namespace bubbledem::render
