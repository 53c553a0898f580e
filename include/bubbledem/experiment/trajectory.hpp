#pragma once
// One trajectory: (Params, Shape) -> TrajectoryResult, with no global state. Everything
// above it (critical angles, postures, studies) is built from calls to run_trajectory.
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

struct Sample {
  double t_s = 0;
  Eigen::Vector3d x, v, omega;
  Eigen::Quaterniond q;
  double h_m = 0, alpha_rad = 0;
  bool attached = false;
  int stage = 1;  // MODEL.md section 5, assigned once the events are known
  std::array<double, kForceCount> normal_N{};
  double speed() const { return v.norm(); }
};

// Event times (MODEL.md section 5); A is the release at t = 0.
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
  std::string end_reason;  // "rest" | "passed" | "time_limit" | "E" | "D"
  double terminal_velocity_m_s = 0;  // the largest speed before B
  double max_speed_m_s = 0;          // the largest speed over the whole run
  long steps = 0;
  double wall_time_s = 0;

  std::optional<double> collision_angle_deg() const;  // at C
  std::optional<double> induction_time_s() const;     // t_E - t_C
};

// Called now and then with the simulated time (for progress displays).
using ProgressFn = std::function<void(double t_s, int stage_guess)>;

// Free settling is the same for every release offset x0 (the bubble does not act before B),
// so a search over x0 can compute it once: released at x0 = 0, down to a height from which
// no offset can be within the lubrication range yet, z = R_b + h_L + 2 R_circ.
struct SettledStart {
  std::vector<Sample> samples;  // at x0 = y0 = 0, to be shifted by (x0, y0)
  Sample last;
  long steps = 0;
  double max_speed_m_s = 0;
};
SettledStart settle_freely(const Params& p, const Shape& shape);

// Runs from release (or from `start`, shifted to (p.x0_m, p.y0_m)) to the end rule. Throws
// SimulationError on a non-finite state.
TrajectoryResult run_trajectory(const Params& p, const Shape& shape,
                                const ProgressFn& progress = nullptr,
                                const SettledStart* start = nullptr);

// The release orientation: identity for the sphere, else the chosen default posture.
Eigen::Quaterniond release_orientation(const Params& p, const Shape& shape);

}  // namespace bubbledem
