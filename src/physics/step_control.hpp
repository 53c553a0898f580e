#pragma once
// Adaptive time-step control (numerics.mode = "adaptive"): the step is the largest that
// keeps every change it makes small, each limit a named fraction (numerics.* keys):
//  - the path: |v| dt <= path_fraction R;  the rotation: |omega| dt <= max_rotation_rad;
//  - the film: an approach closes at most gap_fraction of the gap, |v_n| dt <= f (h - h_target),
//    where h_target is the rupture thickness before rupture (so D is not overshot);
//  - attached: |d alpha/dt| dt <= max_alpha_change_rad (resolves the TPCL transient);
//  - explicit surface forces: dt <= 0.1 max(c_n / k, sqrt(m / k)), k = |dF/dh|, c_n the
//    normal damping (their growth time, overdamped or inertial).
// Stiff velocity-linear terms need no limit: they are implicit (force_model.hpp).
#include "bubbledem/params.hpp"
#include "bubbledem/physics/force_model.hpp"

namespace bubbledem {

struct StepLimits {
  double speed_m_s, omega_rad_s, v_n_m_s, h_m, alpha_rate_rad_s;
};

double adaptive_dt(const Params& p, const Derived& d, const ForceAssembly& a, bool attached,
                   const StepLimits& s);

}  // namespace bubbledem
