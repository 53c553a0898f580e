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
#include "bubbledem/physics/trajectory_result.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

// Called now and then with the simulated time (for progress displays).
using ProgressFn = std::function<void(double t_s, int stage_guess)>;

// What varies between the runs of one Model: the release point's offsets from the bubble's
// axis (release.x0_um, release.y0_um) and where the run stops (run.stop_at).
struct RunSpec {
  double x0_m = 0, y0_m = 0;
  StopAt stop_at = StopAt::rest;
  // When set, the run ends ("collided") the first time the gap is at or below this.
  std::optional<double> collision_gap_m;
  // The release height of the centre of mass (a swarm's particle); empty: the experiment's
  // release.height_bubble_radii.
  std::optional<double> z0_m;
  // The velocity at release (a swarm's particle); empty: at rest, or with the liquid.
  std::optional<Eigen::Vector3d> v0_m_s;
  // A run whose rows are kept (written, returned): the rows it takes from a shared prefix get
  // the gap and the forces' normal components at its own offset (the prefix's are x0 = 0's).
  // A search's outcome runs leave them, to save the work.
  bool offset_prefix_rows = false;
};
RunSpec run_spec(const Params& p);  // the experiment's own
// A release offset and a stop rule, released at the experiment's height and velocity.
RunSpec run_spec_at(double x0_m, double y0_m, StopAt stop_at,
                    std::optional<double> collision_gap_m = std::nullopt);

// Free settling is the same for every release offset x0 (the bubble does not act before B;
// not so in a flow: there the prefix is the release state alone and is not used),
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
