#include "bubbledem/physics/simulation.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/forces.hpp"
#include "bubbledem/physics/step_control.hpp"

namespace bubbledem {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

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

}  // namespace

Simulation::Simulation(const Params& p, const Shape& shape, const Eigen::Quaterniond& q,
                       const Eigen::Vector3d& x0)
    : p_(p), d_(derive(p, shape.equivalent_radius_m)), R_circ_(shape.circumscribed_radius_m) {
  // The surface film model's particle is the hull rounded by r_e (docs/surface_model.md);
  // its mass and inertia stay the sharp hull's (r_e << R: a relative change ~ 3 r_e A / V R).
  bool surface = p.film_model == FilmModel::surface && !shape.is_sphere;
  collision_shape_ = make_collision_shape(shape, surface ? p.edge_radius_m : 0);
  if (surface) {
    surface_ = std::make_unique<SurfaceGeometry>(make_surface_geometry(shape, p.edge_radius_m));
    sei_cache_.extent_m = shape.circumscribed_radius_m + p.edge_radius_m;
    sei_cache_.gap_fraction = p.film_reuse_fraction;
  }
  inertia_local_ = d_.mass_kg * shape.inertia_per_mass_m2;
  // Exact mass and principal inertia from the polyhedron, never Bullet's bounding-box
  // estimate (calculateLocalInertia); no sleeping, no damping (MODEL.md section 8).
  btRigidBody::btRigidBodyConstructionInfo info(d_.mass_kg, nullptr, collision_shape_.get(),
                                                bt(inertia_local_));
  info.m_linearDamping = info.m_angularDamping = 0;
  info.m_linearSleepingThreshold = info.m_angularSleepingThreshold = 0;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
  btTransform pose(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(x0));
  body_->setCenterOfMassTransform(pose);
  // A polyhedron's gap is certified against GJK stopping early (gap.hpp).
  gap_query_ = shape.is_sphere
                   ? std::make_unique<GapQuery>(*collision_shape_, p.bubble_radius_m)
                   : std::make_unique<GapQuery>(*collision_shape_, p.bubble_radius_m, shape,
                                                surface ? p.edge_radius_m : 0);
  update_contact();
}

Simulation::~Simulation() = default;

void Simulation::set_state(double t_s, long steps, const ParticleState& s,
                           const Eigen::Quaterniond& q) {
  body_->setCenterOfMassTransform(btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(s.x)));
  body_->setLinearVelocity(bt(s.v));
  body_->setAngularVelocity(bt(s.omega));
  t_ = t_s;
  steps_ = steps;
  dt_ = 0;
  update_contact();
}

ParticleState Simulation::state() const {
  return {eig(body_->getCenterOfMassPosition()), eig(body_->getLinearVelocity()),
          eig(body_->getAngularVelocity())};
}

Eigen::Quaterniond Simulation::orientation() const {
  btQuaternion q = body_->getOrientation();
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
}

Mat6 Simulation::mass_matrix() const {
  Eigen::Matrix3d R = rotation();
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = d_.mass_kg * Eigen::Matrix3d::Identity();
  M.bottomRightCorner<3, 3>() = R * inertia_local_.asDiagonal() * R.transpose();
  return M;
}

Eigen::Matrix3d Simulation::rotation() const {
  return rotation_of(body_->getCenterOfMassTransform());
}

// The gap at the current pose, film rupture (MODEL.md section 4) and the central angle.
void Simulation::update_contact() {
  gap_ = (*gap_query_)(body_->getCenterOfMassTransform());
  ruptured_now_ = false;
  if (!film_.attached && gap_.h_m <= d_.h_crit) film_.attached = ruptured_now_ = true;
  double alpha_old = film_.alpha_rad;
  film_.alpha_rad = film_.attached ? forces::central_angle_rad(d_.h_crit - gap_.h_m, d_.R) : 0;
  alpha_rate_ = dt_ > 0 ? (film_.alpha_rad - alpha_old) / dt_ : 0;
}

double Simulation::choose_dt(const ForceAssembly& a) const {
  if (p_.mode == StepMode::fixed) return p_.fixed_dt_s;
  ParticleState s = state();
  Vec6 u;
  u << s.v, s.omega;
  StepLimits lim{s.v.norm(), s.omega.norm(), a.J.dot(u), gap_.h_m, alpha_rate_};
  return adaptive_dt(p_, d_, a, film_.attached, lim);
}

void Simulation::set_velocity(const Vec6& u) {
  body_->setLinearVelocity(bt(u.head<3>()));
  body_->setAngularVelocity(bt(u.tail<3>()));
}

void Simulation::step() {
  ParticleState s = state();
  Mat6 M = mass_matrix();
  SurfaceFilm surface;
  if (surface_) {
    surface.geometry = surface_.get();
    surface.cache = &sei_cache_;
    surface.rotation = rotation();
  }
  ForceAssembly a = assemble_forces(p_, d_, s, gap_, film_, surface_ ? &surface : nullptr);
  Vec6 u;
  u << s.v, s.omega;
  // Euler's equations: the gyroscopic torque -omega x (I omega), explicit.
  Eigen::Vector3d Iw = M.bottomRightCorner<3, 3>() * s.omega;
  a.F.tail<3>() -= s.omega.cross(Iw);
  a.F.head<3>() += spherical_frame_force(s.x, s.v, d_.mass_kg);
  dt_ = choose_dt(a);
  use_midpoint_gap(a, p_, d_, gap_.h_m, a.J_lubrication.dot(u), dt_);
  Mat6 A = M + dt_ * a.C + 0.5 * dt_ * a.C_drag + dt_ * dt_ * a.K;
  Vec6 u_new = A.llt().solve((M - 0.5 * dt_ * a.C_drag) * u + dt_ * a.F);
  check_finite(u_new, "velocity");
  normal_N_ = normal_components(a, u_new, gap_.n, d_, p_);
  // Rotation: Bullet's exponential-map update; translation: about the bubble centre.
  set_velocity(u_new);
  btTransform next;
  body_->predictIntegratedTransform(dt_, next);
  Eigen::Vector3d x = s.x, v_new = u_new.head<3>();
  advance_about_bubble(x, v_new, u_new.head<3>(), dt_);
  next.setOrigin(bt(x));
  body_->proceedToTransform(next);
  u_new.head<3>() = v_new;
  set_velocity(u_new);
  t_ += dt_;
  ++steps_;
  update_contact();
  Vec6 pose_check;
  pose_check << x, gap_.h_m, std::sqrt(u_new.squaredNorm()), film_.alpha_rad;
  check_finite(pose_check, "position, gap or speed");
}

void Simulation::check_finite(const Vec6& values, const char* what) const {
  if (values.allFinite()) return;
  std::ostringstream msg;
  msg << "non-finite " << what << " at t = " << t_ << " s, step " << steps_
      << " (last gap h = " << gap_.h_m << " m, dt = " << dt_ << " s)";
  throw SimulationError(msg.str());
}

}  // namespace bubbledem
