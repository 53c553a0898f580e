#pragma once
// One time step of one particle against the fixed bubble, as named stages (docs/model.md
// section 8; force_model.hpp has the linear system):
//   forces      every force law at the step's start, with Euler's gyroscopic torque and the
//               fictitious forces of motion about the bubble centre;
//   step size   fixed, or the adaptive limits (step_control.hpp);
//   velocity    the linearly implicit solve for the new velocity u';
//   pose        Bullet's exponential-map rotation, the translation about the bubble centre;
//   contact     the new gap, film rupture and the central angle alpha.
#include "bubbledem/physics/force_model.hpp"
#include "bubbledem/physics/model.hpp"
#include "bubbledem/physics/state.hpp"

namespace bubbledem {

// The state at release at x0 in the model's release orientation, its gap measured: at rest in
// quiescent liquid; with a flow, moving with the liquid (its velocity, half its vorticity) plus
// the settling velocity.
State initial_state(const Model& m, const Eigen::Vector3d& x0);

// Moves the state to a given time, pose and velocity (to continue from a shared
// free-settling prefix, see settle_freely) and measures its gap.
void restart(const Model& m, State& s, double t_s, long steps, const ParticleState& particle,
             const Eigen::Quaterniond& q);

// One step; throws SimulationError on a non-finite velocity, pose or gap. It is the stages
// below in this order; a swarm (run/swarm.hpp) calls them itself, to take one step size for
// all its particles and to add the pair terms between begin_step and solve_step.
void step(const Model& m, State& s);

// What another body adds to a particle's step (a swarm's pairs, docs/swarm.md): damping C on
// the particle's own velocity (implicit, as its own laws), and the explicit force F that
// carries the springs and the other body's velocity.
struct PairTerms {
  bool any = false;
  Mat6 C = Mat6::Zero();
  Vec6 F = Vec6::Zero();
};

// One step in the making: the start state, the forces, the step the adaptive limits want
// (before the floor numerics.min_dt_s) and, once solved, the new velocity.
struct StepWork {
  ParticleState p;
  Vec6 u, u_new;
  Mat6 M;
  ForceAssembly a;
  double wanted_s = 0;
  PairTerms pair;
};

// A step is redone (adaptive mode) when its end velocity allows less than half of it: the
// start velocity's limits miss what the step itself does (from rest under a large
// numerics.max_dt_s, or under a huge force). Ordinary steps, whose velocity changes little,
// are never redone; a step is redone at most kMaxRedos times.
constexpr double kRedoWhenOver = 2;
constexpr int kMaxRedos = 30;

StepWork begin_step(const Model& m, State& s);                // forces, wanted step
double floored_step_s(const Model& m, double wanted_s);        // at least numerics.min_dt_s
void solve_step(const Model& m, State& s, StepWork& w, double dt_s);  // the new velocity
double allowed_step_s(const Model& m, const State& s, const StepWork& w);  // at the new one
// Adaptive mode: the solved step is more than kRedoWhenOver x what its end velocity allows.
bool step_needs_redo(const Model& m, const State& s, double allowed_s);
// The checks of a step (collapse, runaway, honoured), the pose and the contact stage; throws
// SimulationError.
void end_step(const Model& m, State& s, const StepWork& w);

// Solves at dt; then, while smaller(dt) gives a smaller step (a redo), solves again at it, at
// most kMaxRedos times. Returns the step solved last. step() and a swarm's step use it.
template <class Solve, class Smaller>
double solve_with_redos(double dt, Solve&& solve, Smaller&& smaller) {
  solve(dt);
  for (int redo = 0; redo < kMaxRedos; ++redo) {
    const double next = smaller(dt);
    if (!(next < dt)) break;
    dt = next;
    solve(dt);
  }
  return dt;
}

}  // namespace bubbledem
