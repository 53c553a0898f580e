#include "experiment/outcome_grid.hpp"

#include <cmath>

namespace bubbledem {

OutcomeGrid::OutcomeGrid(const Params& p, const Shape& shape, double azimuth_rad, StopAt stop)
    : p_(p), shape_(shape), cos_(std::cos(azimuth_rad)), sin_(std::sin(azimuth_rad)),
      k_max_(std::lround(
          std::ceil((p.bubble_radius_m + shape.circumscribed_radius_m) / p.critical_tolerance_m))),
      start_(settle_freely(p, shape)) {
  p_.stop_at = stop;
  steps_ = start_.steps;
}

Params OutcomeGrid::at(long k) const {
  Params q = p_;
  // At azimuth 0 exactly x(k) and 0, so the +x line is the one MODEL.md section 6 searches.
  q.x0_m = x(k) * cos_;
  q.y0_m = x(k) * sin_;
  return q;
}

TrajectoryResult OutcomeGrid::simulate(long k, StopAt to) {
  Params q = at(k);
  q.stop_at = to;
  TrajectoryResult r = run_trajectory(q, shape_, nullptr, &start_);
  steps_ += r.steps - start_.steps;
  ++trajectories_;
  return r;
}

const GridRun& OutcomeGrid::run(long k) {
  auto it = runs_.find(k);
  if (it != runs_.end()) return it->second;
  TrajectoryResult r = simulate(k, p_.stop_at);
  GridRun g{r.captured,           r.events.B.has_value(), r.end_reason, r.collision_angle_deg(),
            r.induction_time_s(), r.steps - start_.steps};
  return runs_.emplace(k, std::move(g)).first->second;
}

TrajectoryResult OutcomeGrid::rerun(long k, StopAt to) { return simulate(k, to); }

}  // namespace bubbledem
