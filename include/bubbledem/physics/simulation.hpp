#pragma once
// One particle and the fixed bubble: the mutable state of a trajectory and its time step.
// Bullet holds the rigid body (pose, inertia, the exponential-map rotation update) and
// answers the gap query; the force callback (force_model) supplies forces each step.
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include <Eigen/Geometry>
#include <memory>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/force_model.hpp"
#include "bubbledem/physics/gap.hpp"
#include "bubbledem/physics/surface_forces.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

class Simulation {
 public:
  Simulation(const Params& p, const Shape& shape, const Eigen::Quaterniond& orientation,
             const Eigen::Vector3d& x0);
  ~Simulation();
  void step();
  // Continues from a given state (a shared free-settling prefix, see settle_freely).
  void set_state(double t_s, long steps, const ParticleState& s, const Eigen::Quaterniond& q);

  double time_s() const { return t_; }
  long steps() const { return steps_; }
  double last_dt_s() const { return dt_; }
  ParticleState state() const;
  Eigen::Quaterniond orientation() const;
  const Gap& gap() const { return gap_; }
  const FilmState& film() const { return film_; }
  double alpha_rate_rad_s() const { return alpha_rate_; }
  bool ruptured_this_step() const { return ruptured_now_; }
  const std::array<double, kForceCount>& normal_forces_N() const { return normal_N_; }
  const Derived& derived() const { return d_; }
  double circumscribed_radius_m() const { return R_circ_; }

 private:
  double choose_dt(const ForceAssembly& a) const;
  Eigen::Matrix3d rotation() const;  // body -> world
  Mat6 mass_matrix() const;
  void update_contact();
  void set_velocity(const Vec6& u);
  void check_finite(const Vec6& values, const char* what) const;

  Params p_;
  Derived d_;
  double R_circ_;
  Eigen::Vector3d inertia_local_;
  std::unique_ptr<btConvexShape> collision_shape_;
  std::unique_ptr<btRigidBody> body_;
  std::unique_ptr<GapQuery> gap_query_;
  // film.model = "surface" (a polyhedron): the rounded hull's precomputed geometry.
  std::unique_ptr<SurfaceGeometry> surface_;
  SeiCache sei_cache_;
  Gap gap_;
  FilmState film_;
  double t_ = 0, dt_ = 0, alpha_rate_ = 0;
  long steps_ = 0;
  bool ruptured_now_ = false;
  std::array<double, kForceCount> normal_N_{};
};

}  // namespace bubbledem
