#pragma once
// A swarm's particle pairs (docs/swarm.md, "Pairs"): candidates from Bullet's dynamic-AABB-tree
// broadphase (btDbvtBroadphase) over boxes of each particle's reach, sorted by index so that
// the sums are the same whatever Bullet's memory layout; then each candidate's gap (pair_gap)
// and law (pair_contact) as terms of both particles' steps.
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>

#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "bubbledem/physics/pair_gap.hpp"
#include "bubbledem/physics/step.hpp"

namespace bubbledem {

class PairFinder {
 public:
  explicit PairFinder(const std::vector<double>& reach_m);
  ~PairFinder();
  void remove(int i);  // a particle that left the swarm
  // The overlapping boxes (centre +- reach) of the particles still in, as (i, j), i < j, sorted.
  std::vector<std::pair<int, int>> candidates(const std::vector<Eigen::Vector3d>& x_m);

 private:
  btDbvtBroadphase broadphase_;
  std::vector<double> reach_m_;
  std::vector<int> ids_;
  std::vector<btBroadphaseProxy*> proxies_;
};

// What one pair did in this step.
struct PairOutcome {
  double step_limit_s = std::numeric_limits<double>::infinity();
  bool in_range = false, in_contact = false;
  double overlap_fraction = 0;  // overlap / reduced radius
};

struct PairSide {
  const Model* model;
  const State* state;
  StepWork* work;
};

// What a pair keeps from step to step: its gap query's workspace (GJK's warm start) and, in
// contact, its tangential spring's stretch with what the step's end needs to advance it.
struct PairState {
  PairGapQuery query;
  Eigen::Vector3d stretch_m = Eigen::Vector3d::Zero();  // xi, in the tangent plane
  bool spring_on = false;  // the spring acts in this step (in contact, pressed, stiffness > 0)
  Eigen::Vector3d n, r_a, r_b;  // this step's normal and contact arms
};

// The pair's normal law (spring, dashpot, lubrication) and friction, added to both sides'
// PairTerms: implicit in each particle's own velocity, the other's explicit. The tangential
// spring acts with its stretch at the step's start.
PairOutcome add_pair_terms(const PairSettings& s, PairState& state, PairSide a, PairSide b);

// After the step (its new velocities u_a', u_b'), for a pair whose spring acted in it
// (spring_on): the spring stretched by the contact points' tangential relative displacement
// v_t' dt, as the pose moves with the new velocity.
void advance_pair_spring(PairState& state, const Vec6& u_a_new, const Vec6& u_b_new, double dt_s);

// Every candidate pair's state, kept while it stays a candidate.
class PairQueries {
 public:
  PairState& operator[](std::pair<int, int> ij) { return states_[ij]; }
  void keep_only(const std::vector<std::pair<int, int>>& pairs);

 private:
  std::map<std::pair<int, int>, PairState> states_;
};

}  // namespace bubbledem
