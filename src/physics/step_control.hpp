#pragma once
// Adaptive time-step control (numerics.mode = "adaptive"): the step is the largest that
// keeps every change it makes small, each limit a named fraction (numerics.* keys):
//  - the path: |v| dt <= path_fraction R;  the rotation: |omega| dt <= max_rotation_rad;
//  - the film: an approach closes at most gap_fraction of the gap, |v_n| dt <= f (h - h_target),
//    where h_target is the rupture thickness before rupture (so D is not overshot);
//  - attached: |d alpha/dt| dt <= max_alpha_change_rad (resolves the TPCL transient);
//  - explicit surface forces: dt <= 0.1 max(c_n / k, sqrt(m / k)), k = |dF/dh|, c_n the
//    normal damping (their growth time, overdamped or inertial).
// Stiff velocity-linear terms need no limit: they are implicit (force_model.hpp). The limits
// are taken at the start velocity and checked at the end one (kRedoWhenOver, step.hpp).
#include "bubbledem/params.hpp"
#include "bubbledem/physics/force_model.hpp"

namespace bubbledem {

// The largest step the limits allow at the velocity u (the caller keeps it at least
// numerics.min_dt_s), the film and stiffness limits over every row that tracks a gap.
double adaptive_dt(const Params& p, const Derived& d, const ForceAssembly& a, const Vec6& u,
                   double alpha_rate_rad_s);

// The redo of a step its end velocity does not allow: kRedoWhenOver, kMaxRedos and
// solve_with_redos (step.hpp, public: a swarm redoes its shared step by them too).

// After the step, whatever the mode and bounds: a free particle's approach to the bubble in one
// step, dt max(-v_n', 0), must stay within half the gap left before rupture (at least 1 % of
// h_crit), and a step must not move it farther than its own radius. Throws SimulationError
// naming the setting that cannot be honoured.
void check_step_honoured(const Params& p, const Derived& d, bool attached, double h_m,
                         double v_n_new_m_s, double speed_new_m_s, double dt_s);

// A step-size collapse: this many consecutive adaptive steps at numerics.min_dt_s (1 ms of
// simulated time at the default 1e-9 s) end the run as numerical.
constexpr long kCollapseAfterSteps = 1000000;

// A runaway: a speed above d.runaway_speed_m_s (1000 x the particle's Stokes settling speed,
// at least 1 m/s). Throws SimulationError.
void check_speed(const Derived& d, double speed_m_s);

}  // namespace bubbledem
