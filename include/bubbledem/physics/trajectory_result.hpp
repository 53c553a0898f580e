#pragma once
// What one trajectory gives: its samples (the state after a step, decimated), the event
// times (docs/model.md section 5) and the outcome. Plain data: run/ produces it, io/ writes it.
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"

namespace bubbledem {

struct Sample {
  double t_s = 0;
  Eigen::Vector3d x, v, omega;
  Eigen::Quaterniond q;
  double h_m = 0, alpha_rad = 0;
  bool attached = false;
  int stage = 1;  // docs/model.md section 5, assigned once the events are known
  std::array<double, kForceCount> normal_N{};
  double speed() const { return v.norm(); }
};

// Event times (docs/model.md section 5); A is the release at t = 0.
struct Events {
  std::optional<Sample> B, C, D, E, end;
};

struct TrajectoryResult {
  Params params;  // fully resolved (chemistry filled in)
  std::string shape_name;
  double equivalent_radius_m = 0;
  std::vector<Sample> samples;  // decimated, plus one row at every event, in time order
  Events events;
  bool captured = false;
  // "rest" | "passed" | "rose" | "time_limit" | "step_limit" | "E" | "D" | "numerical"
  std::string end_reason;
  std::string error;  // end_reason "numerical": what failed, at which step and time
  double terminal_velocity_m_s = 0;  // the largest speed before B
  double max_speed_m_s = 0;          // the largest speed over the whole run
  long steps = 0;
  double wall_time_s = 0;

  std::optional<double> collision_angle_deg() const;  // at C
  std::optional<double> induction_time_s() const;     // t_E - t_C
};

}  // namespace bubbledem
