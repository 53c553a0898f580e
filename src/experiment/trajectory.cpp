#include "bubbledem/experiment/trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bubbledem/geometry/postures.hpp"
#include "bubbledem/physics/simulation.hpp"
#include "experiment/stage_detector.hpp"

namespace bubbledem {
namespace {

Sample sample_of(const Simulation& sim) {
  Sample s;
  ParticleState st = sim.state();
  s.t_s = sim.time_s();
  s.x = st.x;
  s.v = st.v;
  s.omega = st.omega;
  s.q = sim.orientation();
  s.h_m = sim.gap().h_m;
  s.alpha_rad = sim.film().alpha_rad;
  s.attached = sim.film().attached;
  s.normal_N = sim.normal_forces_N();
  return s;
}

// MODEL.md section 5, "end"; plus the early stops of run.stop_at.
std::optional<std::string> end_reason(const Params& p, const Simulation& sim,
                                      const StageDetector& det) {
  const Derived& d = sim.derived();
  ParticleState s = sim.state();
  if (sim.film().attached) {
    if (p.stop_at == StopAt::rupture) return "D";
    if (p.stop_at == StopAt::stable_tpcl && det.events().E) return "E";
    bool at_rest = s.v.norm() < p.rest_speed_m_s &&
                   s.omega.norm() * sim.circumscribed_radius_m() < p.rest_speed_m_s;
    if (at_rest && det.events().E) return "rest";
  } else if (s.x.z() < -(p.bubble_radius_m + 2 * d.R)) {
    return "passed";
  }
  if (sim.time_s() >= p.max_time_s) return "time_limit";
  return std::nullopt;
}

void merge_event_rows(TrajectoryResult& r) {
  for (const auto* e : {&r.events.B, &r.events.C, &r.events.D, &r.events.E, &r.events.end})
    if (*e) r.samples.push_back(**e);
  std::stable_sort(r.samples.begin(), r.samples.end(),
                   [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
  r.samples.erase(std::unique(r.samples.begin(), r.samples.end(),
                              [](const Sample& a, const Sample& b) { return a.t_s == b.t_s; }),
                  r.samples.end());
  for (auto& s : r.samples) s.stage = stage_at(r.events, s.t_s);
}

}  // namespace

Eigen::Quaterniond release_orientation(const Params& p, const Shape& shape) {
  if (p.release_orientation_wxyz) {
    const auto& q = *p.release_orientation_wxyz;
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }
  if (shape.is_sphere) return Eigen::Quaterniond::Identity();
  return geometry::default_postures().at(p.posture);
}

namespace {

Eigen::Vector3d release_point(const Params& p) {
  return {p.x0_m, p.y0_m, p.release_height_bubble_radii * p.bubble_radius_m};
}

// Appends s to the decimated samples when it reaches the next sampling time.
void decimate(std::vector<Sample>& out, const Sample& s, double interval, double& next) {
  if (s.t_s < next) return;
  out.push_back(s);
  next = (std::floor(s.t_s / interval) + 1) * interval;
}

}  // namespace

SettledStart settle_freely(const Params& params, const Shape& shape) {
  Params p = params;
  resolve_chemistry(p);
  p.x0_m = p.y0_m = 0;
  Simulation sim(p, shape, release_orientation(p, shape), release_point(p));
  double z_stop = p.bubble_radius_m + sim.derived().h_L + 2 * shape.circumscribed_radius_m;
  SettledStart out;
  out.samples.push_back(sample_of(sim));
  double next_sample = p.sample_interval_s;
  while (sim.state().x.z() > z_stop && sim.time_s() < p.max_time_s) {
    sim.step();
    Sample s = sample_of(sim);
    out.max_speed_m_s = std::max(out.max_speed_m_s, s.speed());
    decimate(out.samples, s, p.sample_interval_s, next_sample);
  }
  out.last = sample_of(sim);
  out.steps = sim.steps();
  return out;
}

TrajectoryResult run_trajectory(const Params& params, const Shape& shape,
                                const ProgressFn& progress, const SettledStart* start) {
  auto wall_start = std::chrono::steady_clock::now();
  TrajectoryResult r;
  r.params = params;
  resolve_chemistry(r.params);
  const Params& p = r.params;
  r.shape_name = shape.name;
  r.equivalent_radius_m = shape.equivalent_radius_m;

  Simulation sim(p, shape, release_orientation(p, shape), release_point(p));
  StageDetector det(sim.derived().h_L, p.stable_alpha_rate_rad_s, p.stable_duration_s);
  if (start) {
    Eigen::Vector3d shift(p.x0_m, p.y0_m, 0);
    for (Sample s : start->samples) r.samples.push_back((s.x += shift, s));
    Sample last = start->last;
    last.x += shift;
    sim.set_state(last.t_s, start->steps, {last.x, last.v, last.omega}, last.q);
    det.observe(last, 0, false);
    r.max_speed_m_s = start->max_speed_m_s;
    det.seed_terminal_speed(start->max_speed_m_s);
  } else {
    r.samples.push_back(sample_of(sim));
  }
  double next_sample = (std::floor(sim.time_s() / p.sample_interval_s) + 1) * p.sample_interval_s;
  double next_progress = 0.05;
  std::optional<std::string> reason;
  while (!reason) {
    sim.step();
    Sample s = sample_of(sim);
    det.observe(s, sim.alpha_rate_rad_s(), sim.ruptured_this_step());
    r.max_speed_m_s = std::max(r.max_speed_m_s, s.speed());
    decimate(r.samples, s, p.sample_interval_s, next_sample);
    if (progress && s.t_s >= next_progress) {
      progress(s.t_s, det.current_stage());
      next_progress += 0.05;
    }
    reason = end_reason(p, sim, det);
    if (reason) det.finish(s);
  }
  r.events = det.events();
  r.end_reason = *reason;
  r.captured = sim.film().attached;
  r.terminal_velocity_m_s = det.terminal_speed();
  r.steps = sim.steps();
  merge_event_rows(r);
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

std::optional<double> TrajectoryResult::collision_angle_deg() const {
  if (!events.C) return std::nullopt;
  const Eigen::Vector3d& x = events.C->x;
  return std::acos(std::clamp(x.z() / x.norm(), -1.0, 1.0)) * 180 / 3.14159265358979323846;
}

std::optional<double> TrajectoryResult::induction_time_s() const {
  if (!events.C || !events.E) return std::nullopt;
  return events.E->t_s - events.C->t_s;
}

}  // namespace bubbledem
