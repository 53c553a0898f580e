#pragma once
// What changes along one trajectory (DESIGN.md "step -> State"): the particle's pose and
// velocity, its gap and film, the time, and the workspaces of the queries that keep something
// from one step to the next (GJK's last separating axis, the film law's workspace,
// e.g. the surface model's integration cache). The fixed part of the problem is the Model (model.hpp); step(const Model&, State&)
// advances a State by one step (step.hpp).
#include <LinearMath/btTransform.h>

#include <Eigen/Geometry>
#include <array>
#include <memory>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/force_model.hpp"
#include "bubbledem/physics/gap.hpp"

namespace bubbledem {

// What a film law keeps from one step to the next (the surface law's integration cache); each
// law derives its own (physics/film/film_law.hpp).
struct FilmWorkspace {
  virtual ~FilmWorkspace() = default;
};

class GapQuery;  // physics/gap_query.hpp

struct State {
  State();
  ~State();
  State(State&&) noexcept;
  State& operator=(State&&) noexcept;

  // The rigid body: Bullet's pose (centre of mass, body -> world), velocities in world axes.
  btTransform pose;
  btVector3 v_m_s, omega_rad_s;
  double t_s = 0;
  double dt_s = 0;  // the last step's
  long steps = 0;
  long steps_at_min_dt = 0;  // adaptive: consecutive steps at numerics.min_dt_s
  Gap gap;
  FilmState film;
  double alpha_rate_rad_s = 0;  // over the last step
  bool ruptured_this_step = false;
  std::array<double, kForceCount> normal_N{};  // every force's normal component, last step
  // Workspaces.
  std::unique_ptr<GapQuery> gap_query;
  std::unique_ptr<FilmWorkspace> film_workspace;  // the film law's, or null

  ParticleState particle() const;
  Eigen::Quaterniond orientation() const;
  Eigen::Matrix3d rotation() const;  // body -> world
};

}  // namespace bubbledem
