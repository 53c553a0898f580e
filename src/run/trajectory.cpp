#include "bubbledem/run/trajectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/step.hpp"
#include "run/out_of_range.hpp"
#include "run/trajectory_run.hpp"

namespace bubbledem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Sample sample_of(const State& st) {
  Sample s;
  ParticleState p = st.particle();
  s.t_s = st.t_s;
  s.x = p.x;
  s.v = p.v;
  s.omega = p.omega;
  s.q = st.orientation();
  s.h_m = st.gap.h_m;
  s.alpha_rad = st.film.alpha_rad;
  s.attached = st.film.attached;
  s.normal_N = st.normal_N;
  return s;
}

// docs/model.md section 5, "end"; plus the early stops of run.stop_at (with "D", also
// `passed` as soon as the particle is out of the bubble's range for good).
std::optional<EndReason> end_reason(const Model& m, StopAt stop_at,
                                    const std::optional<double>& collision_gap_m, const State& st,
                                    const StageDetector& det) {
  const Params& p = m.params;
  ParticleState s = st.particle();
  if (collision_gap_m && st.gap.h_m <= *collision_gap_m) return EndReason::collided;
  if (st.film.attached) {
    if (stop_at == StopAt::rupture) return EndReason::rupture;
    if (stop_at == StopAt::stable_tpcl && det.events().E) return EndReason::stable_tpcl;
    bool at_rest = s.v.norm() < p.rest_speed_m_s &&
                   s.omega.norm() * m.circumscribed_radius_m() < p.rest_speed_m_s;
    if (at_rest && det.events().E) return EndReason::rest;
  } else if (s.x.z() < -(p.bubble_radius_m + 2 * m.derived.R)) {
    return EndReason::passed;
  } else if (stop_at == StopAt::rupture && det.events().B && out_of_range_for_good(m, s)) {
    return EndReason::passed;  // an outcome run: the outcome is known
  } else if (s.x.z() > p.release_height_bubble_radii * p.bubble_radius_m + 2 * m.derived.R) {
    return EndReason::rose;  // lighter than the liquid: it never reaches the bubble
  }
  if (st.t_s >= p.max_time_s) return EndReason::time_limit;
  if (st.steps >= p.max_steps) return EndReason::step_limit;
  return std::nullopt;
}

void merge_event_rows(TrajectoryResult& r) {
  for (const EventInfo& e : kEvents)
    if (const auto& s = r.events.*e.sample) r.samples.push_back(*s);
  std::stable_sort(r.samples.begin(), r.samples.end(),
                   [](const Sample& a, const Sample& b) { return a.t_s < b.t_s; });
  r.samples.erase(std::unique(r.samples.begin(), r.samples.end(),
                              [](const Sample& a, const Sample& b) { return a.t_s == b.t_s; }),
                  r.samples.end());
  for (auto& s : r.samples) s.stage = stage_at(r.events, s.t_s);
}

Eigen::Vector3d release_point(const Params& p, double x0_m, double y0_m) {
  return {x0_m, y0_m, p.release_height_bubble_radii * p.bubble_radius_m};
}

// Appends s to the decimated samples when it reaches the next sampling time.
void decimate(std::vector<Sample>& out, const Sample& s, double interval, double& next) {
  if (s.t_s < next) return;
  out.push_back(s);
  next = next_sample_time_s(s.t_s, interval);
}

// The gap and every force's normal component of rows moved from the shared prefix to this
// run's offset, at each row's own state (a probe State of its own, so that the run's GJK is
// untouched). The prefix ends beyond h_L: gravity, buoyancy and drag are the only forces.
void remeasure(const Model& m, const Eigen::Vector3d& release, std::vector<Sample>& rows) {
  State probe = initial_state(m, release);
  for (Sample& s : rows) {
    restart(m, probe, s.t_s, 0, {s.x, s.v, s.omega}, s.q);
    const StepWork w = begin_step(m, probe);
    Vec6 u;
    u << s.v, s.omega;
    s.h_m = probe.gap.h_m;
    s.normal_N = normal_components(w.a, u, probe.gap.n, m.derived, m.params);
  }
}

// The state at the start of a run: at release, or the shared prefix moved to (x0, y0).
State start_state(const Model& m, const RunSpec& spec, const SettledStart* start,
                  TrajectoryResult& r, StageDetector& det) {
  // Measured at the release point even when a prefix follows: GJK starts each query from the
  // last one's separating axis, so the prefix's first gap depends on this one (to the bit).
  Eigen::Vector3d x0 = release_point(m.params, spec.x0_m, spec.y0_m);
  if (spec.z0_m) x0.z() = *spec.z0_m;
  State st = initial_state(m, x0);
  if (spec.v0_m_s) st.v_m_s = btVector3(spec.v0_m_s->x(), spec.v0_m_s->y(), spec.v0_m_s->z());
  if (!start || m.flow) {  // with a flow, free settling depends on the offset
    r.samples.push_back(sample_of(st));
    return st;
  }
  Eigen::Vector3d shift(spec.x0_m, spec.y0_m, 0);
  for (Sample s : start->samples) r.samples.push_back((s.x += shift, s));
  if (spec.offset_prefix_rows && shift != Eigen::Vector3d::Zero()) remeasure(m, x0, r.samples);
  Sample last = start->last;
  last.x += shift;
  restart(m, st, last.t_s, start->steps, {last.x, last.v, last.omega}, last.q);
  det.observe(last, 0, false);
  r.max_speed_m_s = start->max_speed_m_s;
  det.seed_terminal_speed(start->max_speed_m_s);
  return st;
}

}  // namespace

RunSpec run_spec_at(double x0_m, double y0_m, StopAt stop_at,
                    std::optional<double> collision_gap_m) {
  RunSpec s;
  s.x0_m = x0_m;
  s.y0_m = y0_m;
  s.stop_at = stop_at;
  s.collision_gap_m = collision_gap_m;
  return s;
}

RunSpec run_spec(const Params& p) { return run_spec_at(p.x0_m, p.y0_m, p.stop_at); }

SettledStart settle_freely(const Model& m) {
  const Params& p = m.params;
  State st = initial_state(m, release_point(p, 0, 0));
  double z_stop = p.bubble_radius_m + m.derived.h_L + 2 * m.circumscribed_radius_m();
  SettledStart out;
  out.samples.push_back(sample_of(st));
  if (m.flow) z_stop = kInfinity;  // not shared: run_trajectory starts every offset afresh
  double next_sample = next_sample_time_s(st.t_s, p.sample_interval_s);
  const double z_rose = p.release_height_bubble_radii * p.bubble_radius_m + 2 * m.derived.R;
  while (st.particle().x.z() > z_stop && st.particle().x.z() < z_rose && st.t_s < p.max_time_s &&
         st.steps < p.max_steps) {
    step(m, st);
    Sample s = sample_of(st);
    out.max_speed_m_s = std::max(out.max_speed_m_s, s.speed());
    decimate(out.samples, s, p.sample_interval_s, next_sample);
  }
  out.last = sample_of(st);
  out.steps = st.steps;
  return out;
}

TrajectoryRun::TrajectoryRun(const Model& m, const RunSpec& spec, const SettledStart* start)
    : m_(&m),
      spec_(spec),
      wall_start_(std::chrono::steady_clock::now()),
      det_(m.derived.h_L, m.params.stable_alpha_rate_rad_s, m.params.stable_duration_s) {
  r_.params = m.params;
  r_.params.x0_m = spec.x0_m;
  r_.params.y0_m = spec.y0_m;
  r_.params.stop_at = spec.stop_at;
  r_.shape_name = m.shape->name;
  r_.equivalent_radius_m = m.shape->equivalent_radius_m;
  st_ = start_state(m, spec, start, r_, det_);
  next_sample_ = next_sample_time_s(st_.t_s, r_.params.sample_interval_s);
  last_good_ = sample_of(st_);
}

void TrajectoryRun::fail(const SimulationError& e) {
  det_.finish(last_good_);
  r_.error = fmt::format("after step {} (t = {:g} s, the last good state): {}", st_.steps,
                         last_good_.t_s, e.what());
  reason_ = EndReason::numerical;
}

const std::optional<EndReason>& TrajectoryRun::observe(const ProgressFn& progress) {
  Sample s = sample_of(st_);
  last_good_ = s;
  det_.observe(s, st_.alpha_rate_rad_s, st_.ruptured_this_step);
  r_.max_speed_m_s = std::max(r_.max_speed_m_s, s.speed());
  decimate(r_.samples, s, r_.params.sample_interval_s, next_sample_);
  if (progress && s.t_s >= next_progress_) {
    progress(s.t_s, det_.current_stage());
    next_progress_ += 0.05;
  }
  reason_ = end_reason(*m_, spec_.stop_at, spec_.collision_gap_m, st_, det_);
  return reason_;
}

TrajectoryResult TrajectoryRun::finish() {
  if (!reason_) throw std::logic_error("TrajectoryRun::finish before an end reason");
  if (*reason_ != EndReason::numerical) det_.finish(last_good_);
  r_.events = det_.events();
  r_.end_reason = *reason_;
  r_.captured = st_.film.attached;
  r_.terminal_velocity_m_s = det_.terminal_speed();
  r_.steps = st_.steps;
  merge_event_rows(r_);
  r_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  return std::move(r_);
}

TrajectoryResult run_trajectory(const Model& m, const RunSpec& spec, const ProgressFn& progress,
                                const SettledStart* start) {
  TrajectoryRun run(m, spec, start);
  while (!run.reason()) {
    try {
      step(m, run.state());
    } catch (const SimulationError& e) {
      run.fail(e);
      break;
    }
    run.observe(progress);
  }
  return run.finish();
}

TrajectoryResult run_trajectory(const Params& p, const Shape& shape, const ProgressFn& progress) {
  return run_trajectory(compile(p, shape), run_spec(p), progress);
}

}  // namespace bubbledem
