#pragma once
// The runs of a search along one release ray: offsets r = k * grid (grid =
// critical.tolerance_um) from the bubble's axis at azimuth beta (0: the +x axis, the line of
// docs/model.md section 6), each run once from one shared free-settling prefix. Internal to the
// critical search and the capture map.
#include <map>
#include <optional>
#include <string>

#include "bubbledem/run/trajectory.hpp"

namespace bubbledem {

// What a search keeps of one run.
struct GridRun {
  bool captured = false;
  bool reached = false;                    // event B: the bubble acted at all
  EndReason end_reason{};
  std::optional<double> angle_deg;         // the collision angle (at C)
  std::optional<double> induction_time_s;  // when the runs go on to E
  long steps = 0;                          // beyond the shared prefix
};

class OutcomeGrid {
 public:
  // Runs end at `stop` (rupture: enough for the outcome, as attached particles stay attached;
  // stable_tpcl: also the induction time).
  OutcomeGrid(const Model& m, double azimuth_rad = 0, StopAt stop = StopAt::rupture);
  double grid_m() const { return m_.params.critical_tolerance_m; }
  double x(long k) const { return static_cast<double>(k) * grid_m(); }
  // The largest k to search: the offset R_b + R_circ rounded up to the grid.
  long k_max() const { return k_max_; }
  const GridRun& run(long k);
  bool captured(long k) { return run(k).captured; }
  // The trajectory at x(k) again, to E or to rest, for phi and tau; its rows are kept.
  TrajectoryResult rerun(long k, StopAt to);
  const std::map<long, GridRun>& runs() const { return runs_; }
  int trajectories() const { return trajectories_; }
  long steps() const { return steps_; }

 private:
  TrajectoryResult simulate(long k, StopAt to, bool kept);  // kept: RunSpec::offset_prefix_rows

  const Model& m_;
  StopAt stop_;
  double cos_, sin_;
  long k_max_;
  SettledStart start_;
  std::map<long, GridRun> runs_;
  int trajectories_ = 0;
  long steps_ = 0;
};

}  // namespace bubbledem
