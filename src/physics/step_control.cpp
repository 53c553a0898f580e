#include "physics/step_control.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "bubbledem/error.hpp"

namespace bubbledem {

double adaptive_dt(const Params& p, const Derived& d, const ForceAssembly& a, const Vec6& u,
                   double alpha_rate_rad_s) {
  double dt = p.max_dt_s;
  auto limit = [&dt](double change_allowed, double rate) {
    if (rate > 0) dt = std::min(dt, change_allowed / rate);
  };
  const Eigen::Vector3d v = u.head<3>(), omega = u.tail<3>();
  limit(p.path_fraction * d.R, v.norm());
  limit(p.max_rotation_rad, omega.norm());
  bool attached = false;
  for (const ContactRow& row : a.rows) {
    if (!row.tracks_gap) continue;
    attached = attached || row.film.attached;
    const double v_n = row.J.dot(u), h = row.gap_m;
    if (row.film.attached || !(v_n < 0) || !(h < d.h_L)) continue;
    double target = std::max(h - d.h_crit, 0.0);
    limit(p.gap_fraction * std::max(target, 0.01 * d.h_crit), -v_n);
  }
  if (attached) limit(p.max_alpha_change_rad, std::abs(alpha_rate_rad_s));
  // Each stiff row's limit 0.1 max(c_n / k, sqrt(m / k)) is at least 0.1 sqrt(m / k): a row
  // whose 0.1 sqrt(m / k) does not undercut dt cannot lower it, and its c_n is not needed.
  Mat6 C_total;
  bool summed = false;
  for (const ContactRow& row : a.rows) {
    const double k = row.surface_stiffness_N_m;
    if (!row.tracks_gap || !(k > 0)) continue;
    const double inertial = std::sqrt(d.mass_kg / k);
    if (0.1 * inertial >= dt) continue;
    if (!summed) C_total = a.C + a.C_drag, summed = true;
    double c_n = row.J * C_total * row.J.transpose();
    dt = std::min(dt, 0.1 * std::max(c_n / k, inertial));
  }
  return dt;
}

void check_step_honoured(const Params& p, const Derived& d, bool attached, double h_m,
                         double v_n_new_m_s, double speed_new_m_s, double dt_s) {
  const char* setting = p.mode == StepMode::fixed ? "numerics.fixed_dt_s" : "numerics.min_dt_s";
  const double setting_s = p.mode == StepMode::fixed ? p.fixed_dt_s : p.min_dt_s;
  const double approach = dt_s * std::max(-v_n_new_m_s, 0.0);
  const double allowed = std::max(0.5 * (h_m - d.h_crit), 0.01 * d.h_crit);
  if (!attached && approach > allowed)
    throw SimulationError(fmt::format(
        "a step of {:g} s closes {:g} m of the gap {:g} m (at most {:g} m allowed): {} = {:g} s "
        "cannot be honoured; make it smaller{}",
        dt_s, approach, h_m, allowed, setting, setting_s,
        p.mode == StepMode::fixed ? " or use numerics.mode = \"adaptive\"" : ""));
  if (speed_new_m_s * dt_s > d.R)
    throw SimulationError(fmt::format(
        "a step of {:g} s moves the particle {:g} m, more than its radius {:g} m: {} = {:g} s "
        "cannot be honoured; make it smaller",
        dt_s, speed_new_m_s * dt_s, d.R, setting, setting_s));
}

void check_speed(const Derived& d, double speed_m_s) {
  if (speed_m_s > d.runaway_speed_m_s)
    throw SimulationError(fmt::format(
        "runaway: the particle's speed {:g} m/s exceeds 1000 x its Stokes settling speed "
        "({:g} m/s)", speed_m_s, d.runaway_speed_m_s));
}

}  // namespace bubbledem
