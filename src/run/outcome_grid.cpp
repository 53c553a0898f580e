#include "run/outcome_grid.hpp"

#include <cmath>
#include <fmt/format.h>

#include "bubbledem/error.hpp"

namespace bubbledem {

OutcomeGrid::OutcomeGrid(const Model& m, double azimuth_rad, StopAt stop)
    : m_(m), stop_(stop), cos_(std::cos(azimuth_rad)), sin_(std::sin(azimuth_rad)),
      k_max_(std::lround(std::ceil((m.params.bubble_radius_m + m.circumscribed_radius_m()) /
                                   m.params.critical_tolerance_m))),
      start_(settle_freely(m)) {
  steps_ = start_.steps;
}

TrajectoryResult OutcomeGrid::simulate(long k, StopAt to, bool kept) {
  // At azimuth 0 exactly x(k) and 0, so the +x line is the one docs/model.md section 6
  // searches.
  RunSpec spec = run_spec_at(x(k) * cos_, x(k) * sin_, to);
  spec.offset_prefix_rows = kept;
  TrajectoryResult r = run_trajectory(m_, spec, nullptr, &start_);
  if (r.end_reason == EndReason::numerical)  // a search cannot classify it: the search fails
    throw SimulationError(fmt::format("the trajectory from x0 = {:g} um, azimuth {:g} rad: {}",
                                      x(k) * 1e6, std::atan2(sin_, cos_), r.error));
  steps_ += r.steps - start_.steps;
  ++trajectories_;
  return r;
}

const GridRun& OutcomeGrid::run(long k) {
  auto it = runs_.find(k);
  if (it != runs_.end()) return it->second;
  TrajectoryResult r = simulate(k, stop_, false);
  GridRun g{r.captured,           r.events.B.has_value(), r.end_reason, r.collision_angle_deg(),
            r.induction_time_s(), r.steps - start_.steps};
  return runs_.emplace(k, std::move(g)).first->second;
}

TrajectoryResult OutcomeGrid::rerun(long k, StopAt to) { return simulate(k, to, true); }

}  // namespace bubbledem
