#include "physics/step_control.hpp"

#include <algorithm>
#include <cmath>

namespace bubbledem {

double adaptive_dt(const Params& p, const Derived& d, const ForceAssembly& a, bool attached,
                   const StepLimits& s) {
  double dt = p.max_dt_s;
  auto limit = [&dt](double change_allowed, double rate) {
    if (rate > 0) dt = std::min(dt, change_allowed / rate);
  };
  limit(p.path_fraction * d.R, s.speed_m_s);
  limit(p.max_rotation_rad, s.omega_rad_s);
  if (!attached && s.v_n_m_s < 0 && s.h_m < d.h_L) {
    double target = std::max(s.h_m - d.h_crit, 0.0);
    limit(p.gap_fraction * std::max(target, 0.01 * d.h_crit), -s.v_n_m_s);
  }
  if (attached) limit(p.max_alpha_change_rad, std::abs(s.alpha_rate_rad_s));
  double k = a.surface_stiffness_N_m;
  if (k > 0) {
    double c_n = a.J * (a.C + a.C_drag) * a.J.transpose();
    dt = std::min(dt, 0.1 * std::max(c_n / k, std::sqrt(d.mass_kg / k)));
  }
  return std::max(dt, p.min_dt_s);
}

}  // namespace bubbledem
