#pragma once
// What a swarm run gives (run/swarm.hpp produces it, io/swarm_writer.hpp writes it): every
// particle's own TrajectoryResult, the swarm's time series and its cost. Plain data.
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/trajectory_result.hpp"
#include "bubbledem/shape.hpp"
#include "bubbledem/swarm_settings.hpp"

namespace bubbledem {

// One row of the swarm's time series (every SwarmSettings::sample_interval_s, and the end).
struct SwarmSeriesRow {
  double t_s = 0;
  int captured = 0;              // particles attached to the bubble (film ruptured, TPCL) now
  double captured_fraction = 0;  // captured / N
  // The fraction of the bubble's area under the attached particles: each particle's
  // projection along the bubble normal through its centre, scaled to the bubble surface
  // (R_b / |x|)^2, summed over the attached particles, divided by 4 pi R_b^2.
  double coverage_fraction = 0;
  int detachments = 0;           // attached particles knocked off so far
  int active = 0;                // particles still simulated (not passed, rose or failed)
  int pairs_in_range = 0;        // pairs within their interaction range
  int contacts = 0;              // pairs overlapping
};

struct SwarmParticle {
  int id = 0;                    // 0-based, the order of SwarmSettings
  Shape shape;                   // at the particle's diameter (for VTK and rendering)
  // Its run as `simulate` would report it (samples at output.sample_interval_s and its events;
  // end_reason, captured, ...). A particle still moving when the swarm ends has end_reason
  // time_limit or step_limit.
  TrajectoryResult result;
  int detachments = 0;
  // |m (v' - v) / dt| of its last step: the resultant of every force on it (0 in equilibrium).
  double residual_force_N = 0;
};

struct SwarmResult {
  Params base;                   // the experiment every particle shares (resolved)
  SwarmSettings settings;
  std::vector<SwarmParticle> particles;
  std::vector<SwarmSeriesRow> series;
  long steps = 0;                // global steps
  long particle_steps = 0;       // sum over the steps of the particles simulated
  long pair_checks = 0;          // narrow-phase gap queries
  double wall_time_s = 0;
  double max_overlap_fraction = 0;  // the deepest pair overlap seen / the pair's reduced radius

  int captured() const { return series.empty() ? 0 : series.back().captured; }
  double coverage_fraction() const { return series.empty() ? 0 : series.back().coverage_fraction; }
};

}  // namespace bubbledem
