// One time step as named stages (step.hpp).
#include "bubbledem/physics/step.hpp"

#include <LinearMath/btTransformUtil.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/flow_fields.hpp"
#include "physics/film/film_law.hpp"
#include "physics/flow_inertia.hpp"
#include "physics/gap_query.hpp"
#include "physics/step_control.hpp"

namespace bubbledem {
namespace {

btTransform pose_of(const Eigen::Quaterniond& q, const Eigen::Vector3d& x) {
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bt(x));
}

Vec6 velocity_of(const ParticleState& s) {
  Vec6 u;
  u << s.v, s.omega;
  return u;
}

void set_velocity(State& s, const Vec6& u) {
  s.v_m_s = to_bt(u.head<3>());
  s.omega_rad_s = to_bt(u.tail<3>());
}

Mat6 mass_matrix(const Model& m, const Eigen::Matrix3d& R) {
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = m.derived.inertial_mass_kg() * Eigen::Matrix3d::Identity();
  M.bottomRightCorner<3, 3>() = R * m.inertia_local_kg_m2.asDiagonal() * R.transpose();
  return M;
}

void check_finite(const State& s, const Vec6& values, const char* what) {
  if (values.allFinite()) return;
  std::ostringstream msg;
  msg << "non-finite " << what << " at t = " << s.t_s << " s, step " << s.steps
      << " (last gap h = " << s.gap.h_m << " m, dt = " << s.dt_s << " s)";
  throw SimulationError(msg.str());
}

// The fictitious forces of motion described in spherical coordinates about the bubble centre:
// m (|v_t|^2 / r) e_r (centrifugal) and -m (v_r / r) v_t (Coriolis), see advance_about_bubble.
Eigen::Vector3d spherical_frame_force(const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                                      double m) {
  double r = x.norm();
  Eigen::Vector3d e = x / r;
  double v_r = v.dot(e);
  Eigen::Vector3d v_t = v - v_r * e;
  return m * (v_t.squaredNorm() / r * e - v_r / r * v_t);
}

// Moves the centre radially by dt v_r and along a great circle by dt |v_t|, carrying the new
// velocity with it. A straight step would raise the gap by |v_t|^2 dt^2 / 2r per step, a
// spurious drift that at dt ~ 1e-5 s rivals the film's own drainage; in spherical
// coordinates the gap changes by exactly dt v_r, and the fictitious forces restore the
// straight-line dynamics.
void advance_about_bubble(Eigen::Vector3d& x, Eigen::Vector3d& v_new,
                          const Eigen::Vector3d& v_mean, double dt) {
  double r = x.norm();
  Eigen::Vector3d e = x / r;
  double v_r = v_mean.dot(e);
  Eigen::Vector3d v_t = v_mean - v_r * e, axis = e.cross(v_t);
  double r_new = r + dt * v_r;
  if (axis.norm() > 0) {
    Eigen::AngleAxisd turn(dt * v_t.norm() / (0.5 * (r + r_new)), axis.normalized());
    e = turn * e;
    v_new = turn * v_new;
  }
  x = r_new * e;
}

LiquidMotion liquid_motion_at(const Model& m, const Eigen::Vector3d& x) {
  return liquid_motion(*m.flow, m.rise_velocity_m_s, m.params.bubble_radius_m, x);
}

// The liquid's velocity and half its vorticity at the centre (flow.model), as (u, omega).
Vec6 liquid_at(const LiquidMotion& l) {
  Vec6 out;
  out << l.velocity_m_s, l.spin_rad_s;
  return out;
}

// Stage "forces": every law at the start of the step, Euler's gyroscopic torque
// -omega x (I omega) (explicit) and the fictitious forces of the motion about the bubble (on
// the inertial mass, the added mass included). In a flow, the liquid's inertia
// (flow_inertia.hpp).
ForceAssembly stage_forces(const Model& m, State& s, const ParticleState& p,
                           const Eigen::Matrix3d& R, const Mat6& M) {
  ForceAssembly a =
      assemble_forces(m, p, R, s.gap, s.film, s.film_workspace.get());
  if (m.flow) {  // the drag -C_drag (u - liquid): its liquid part is explicit (docs/flow.md)
    const LiquidMotion l = liquid_motion_at(m, p.x);
    a.liquid = liquid_at(l);
    a.F += a.C_drag * a.liquid;
    add_flow_inertia(m.params, m.derived, l.acceleration_m_s2, s.gap.n, a);
  }
  Eigen::Vector3d Iw = M.bottomRightCorner<3, 3>() * p.omega;
  a.F.tail<3>() -= p.omega.cross(Iw);
  a.frame_force = spherical_frame_force(p.x, p.v, m.derived.inertial_mass_kg());
  a.F.head<3>() += a.frame_force;
  return a;
}

// Stage "step size": fixed, or the largest step the adaptive limits allow (before
// numerics.min_dt_s: with_floor).
double stage_step_size(const Model& m, const State& s, const ParticleState& p,
                       const ForceAssembly& a) {
  if (m.params.mode == StepMode::fixed) return m.params.fixed_dt_s;
  return adaptive_dt(m.params, m.derived, a, velocity_of(p), s.alpha_rate_rad_s);
}

// Stage "velocity": (M + dt C + dt/2 C_drag + dt^2 K) u' = (M - dt/2 C_drag) u + dt F, with
// lubrication at the step's mid-point gap; records every force's normal component at u'. A
// swarm's pair terms (StepWork::pair) add to C, K and F, the other particle's velocity explicit.
Vec6 stage_velocity(const Model& m, State& s, StepWork& w, double dt) {
  ForceAssembly& a = w.a;
  const PairTerms& q = w.pair;
  m.film_law->midpoint_lubrication(m, a, w.u, dt);
  Mat6 A = w.M + dt * a.C + 0.5 * dt * a.C_drag + dt * dt * a.K;
  Vec6 F = a.F;
  if (q.any) {  // added only when present: a lone particle's step is unchanged to the bit
    A += dt * q.C;
    F += q.F;
  }
  Vec6 u_new = A.llt().solve((w.M - 0.5 * dt * a.C_drag) * w.u + dt * F);
  check_finite(s, u_new, "velocity");
  s.normal_N = normal_components(a, u_new, s.gap.n, m.derived, m.params);
  if (m.params.on(Force::added_mass)) {  // dv/dt in the world frame: the frame force undone
    const Eigen::Vector3d dv_dt =
        (u_new.head<3>() - w.u.head<3>()) / dt - a.frame_force / m.derived.inertial_mass_kg();
    s.normal_N[static_cast<int>(Force::added_mass)] =
        added_mass_normal_N(m.derived, a, dv_dt, s.gap.n);
  }
  return u_new;
}

// Stage "pose": the rotation by Bullet's exponential-map update, the translation about the
// bubble centre (advance_about_bubble), both with u'.
void stage_pose(State& s, Vec6 u_new) {
  set_velocity(s, u_new);
  btTransform next;
  btTransformUtil::integrateTransform(s.pose, s.v_m_s, s.omega_rad_s, s.dt_s, next);
  Eigen::Vector3d x = to_eigen(s.pose.getOrigin()), v_new = u_new.head<3>();
  advance_about_bubble(x, v_new, u_new.head<3>(), s.dt_s);
  next.setOrigin(to_bt(x));
  s.pose = next;
  u_new.head<3>() = v_new;
  set_velocity(s, u_new);
}

// Stage "contact": the gap at the new pose, film rupture (docs/model.md section 4) and the
// central angle alpha with its rate over the step, as the film law measures them.
void stage_contact(const Model& m, State& s) { m.film_law->measure_contact(m, s); }

double with_floor(const Params& p, double dt) {
  return p.mode == StepMode::adaptive ? std::max(dt, p.min_dt_s) : dt;
}

// A collapse: the adaptive limits want less than numerics.min_dt_s, step after step.
void count_collapse(const Params& p, double wanted_dt, State& s) {
  const bool at_min = p.mode == StepMode::adaptive && wanted_dt < p.min_dt_s;
  s.steps_at_min_dt = at_min ? s.steps_at_min_dt + 1 : 0;
  if (s.steps_at_min_dt < kCollapseAfterSteps) return;
  std::ostringstream msg;
  msg << "the step size collapsed: " << s.steps_at_min_dt
      << " consecutive steps at numerics.min_dt_s = " << p.min_dt_s << " s (gap h = " << s.gap.h_m
      << " m)";
  throw SimulationError(msg.str());
}

std::unique_ptr<GapQuery> make_gap_query(const Model& m) {
  // A polyhedron's gap is certified against GJK stopping early (gap.hpp).
  const btConvexShape& particle = *m.collision_shape;
  const double R_b = m.params.bubble_radius_m;
  if (m.shape->is_sphere) return std::make_unique<GapQuery>(particle, R_b);
  return std::make_unique<GapQuery>(particle, R_b, *m.shape, m.collision_margin_m,
                                    m.hull_search.get());
}

}  // namespace

State::State() = default;
State::~State() = default;
State::State(State&&) noexcept = default;
State& State::operator=(State&&) noexcept = default;

ParticleState State::particle() const {
  return {to_eigen(pose.getOrigin()), to_eigen(v_m_s), to_eigen(omega_rad_s)};
}

Eigen::Quaterniond State::orientation() const {
  btQuaternion q = pose.getRotation();
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

Eigen::Matrix3d State::rotation() const { return rotation_of(pose); }

State initial_state(const Model& m, const Eigen::Vector3d& x0) {
  State s;
  s.pose = pose_of(m.release_orientation, x0);
  s.v_m_s = s.omega_rad_s = btVector3(0, 0, 0);
  if (m.flow) {  // moving with the liquid plus its settling velocity (docs/flow.md, "Release")
    Vec6 u = liquid_at(liquid_motion_at(m, x0));
    u(2) -= settling_speed_m_s(m.params, m.derived);
    set_velocity(s, u);
  }
  s.gap_query = make_gap_query(m);
  s.film_workspace = m.film_law->workspace(m);
  stage_contact(m, s);
  return s;
}

void restart(const Model& m, State& s, double t_s, long steps, const ParticleState& particle,
             const Eigen::Quaterniond& q) {
  s.pose = pose_of(q, particle.x);
  s.v_m_s = to_bt(particle.v);
  s.omega_rad_s = to_bt(particle.omega);
  s.t_s = t_s;
  s.steps = steps;
  s.dt_s = 0;
  stage_contact(m, s);
}

StepWork begin_step(const Model& m, State& s) {
  StepWork w;
  w.p = s.particle();
  w.u = velocity_of(w.p);
  const Eigen::Matrix3d R = s.rotation();  // body -> world, once per step
  w.M = mass_matrix(m, R);
  w.a = stage_forces(m, s, w.p, R, w.M);
  w.wanted_s = stage_step_size(m, s, w.p, w.a);
  return w;
}

double floored_step_s(const Model& m, double wanted_s) { return with_floor(m.params, wanted_s); }

void solve_step(const Model& m, State& s, StepWork& w, double dt_s) {
  s.dt_s = dt_s;
  w.u_new = stage_velocity(m, s, w, dt_s);
}

double allowed_step_s(const Model& m, const State& s, const StepWork& w) {
  const ParticleState end{w.p.x, w.u_new.head<3>(), w.u_new.tail<3>()};
  return stage_step_size(m, s, end, w.a);
}

bool step_needs_redo(const Model& m, const State& s, double allowed_s) {
  return m.params.mode == StepMode::adaptive && s.dt_s > kRedoWhenOver * allowed_s &&
         s.dt_s > m.params.min_dt_s;
}

void end_step(const Model& m, State& s, const StepWork& w) {
  count_collapse(m.params, w.wanted_s, s);
  check_speed(m.derived, w.u_new.head<3>().norm());
  check_step_honoured(m.params, m.derived, s.film.attached, s.gap.h_m, w.a.contact().J.dot(w.u_new),
                      w.u_new.head<3>().norm(), s.dt_s);
  stage_pose(s, w.u_new);
  s.t_s += s.dt_s;
  ++s.steps;
  stage_contact(m, s);
  Vec6 pose_check;
  pose_check << to_eigen(s.pose.getOrigin()), s.gap.h_m, velocity_of(s.particle()).norm(),
      s.film.alpha_rad;
  check_finite(s, pose_check, "position, gap or speed");
}

void step(const Model& m, State& s) {
  StepWork w = begin_step(m, s);
  solve_with_redos(
      floored_step_s(m, w.wanted_s), [&](double dt) { solve_step(m, s, w, dt); },
      [&](double dt) {
        const double allowed = allowed_step_s(m, s, w);
        if (!step_needs_redo(m, s, allowed)) return dt;
        w.wanted_s = allowed;
        return floored_step_s(m, allowed);
      });
  end_step(m, s, w);
}

}  // namespace bubbledem
