#pragma once
// One trajectory: (Model, RunSpec) -> TrajectoryResult, with no global state. Everything
// above it (critical angles, postures, studies) is built from calls to run_trajectory.
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/model.hpp"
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

// What varies between the runs of one Model: the release point's offsets from the bubble's
// axis (release.x0_um, release.y0_um) and where the run stops (run.stop_at).
struct RunSpec {
  double x0_m = 0, y0_m = 0;
  StopAt stop_at = StopAt::rest;
};
RunSpec run_spec(const Params& p);  // the experiment's own

// Free settling is the same for every release offset x0 (the bubble does not act before B),
// so a search over x0 can compute it once: released at x0 = 0, down to a height from which
// no offset can be within the lubrication range yet, z = R_b + h_L + 2 R_circ.
struct SettledStart {
  std::vector<Sample> samples;  // at x0 = y0 = 0, to be shifted by (x0, y0)
  Sample last;
  long steps = 0;
  double max_speed_m_s = 0;
};
SettledStart settle_freely(const Model& m);

// Runs from release (or from `start`, shifted to (x0, y0)) to the end rule. Throws
// SimulationError on a non-finite state.
TrajectoryResult run_trajectory(const Model& m, const RunSpec& spec,
                                const ProgressFn& progress = nullptr,
                                const SettledStart* start = nullptr);

// compile(p, shape), then its run_spec(p).
TrajectoryResult run_trajectory(const Params& p, const Shape& shape,
                                const ProgressFn& progress = nullptr);

}  // namespace bubbledem
