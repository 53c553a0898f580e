#include "bubbledem/physics/trajectory_result.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bubbledem {

std::optional<double> TrajectoryResult::collision_angle_deg() const {
  if (!events.C) return std::nullopt;
  const Eigen::Vector3d& x = events.C->x;
  return std::acos(std::clamp(x.z() / x.norm(), -1.0, 1.0)) * 180 / std::numbers::pi;
}

std::optional<double> TrajectoryResult::induction_time_s() const {
  if (!events.C || !events.E) return std::nullopt;
  return events.E->t_s - events.C->t_s;
}

}  // namespace bubbledem
