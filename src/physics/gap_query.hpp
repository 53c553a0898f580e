#pragma once
// The particle-bubble gap query on Bullet's GJK (docs/model.md section 2): private to physics.
#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <memory>

#include "bubbledem/geometry/hull_search.hpp"
#include "bubbledem/physics/gap.hpp"

namespace bubbledem {

// The bubble is a btSphereShape at the origin, whose core is a point and whose margin is R_b:
// GJK then works on point-versus-hull distances, which stay exact (no EPA) for any overlap
// short of the bubble centre entering the particle.
//
// Given the polyhedron, every answer is certified. Bullet's GJK can stop early on a hull: at
// about 1 % of random poses of irregular-c its gap is tens to hundreds of nm too large (16 nm
// reported as 125 nm), enough to miss a rupture at h_crit ~ 60 nm. Its distance d from the
// bubble centre o to the hull's core is an upper bound; for its normal n, every hull point p
// has |p - o| >= n.(p - o), so L = min over the vertices of n.(v - o) is a lower bound. If
// d - L exceeds 0.01 nm the gap is computed exactly instead (the closest point over the hull's
// triangles, geometry/closest_point.hpp).
//
// Hulls of kClimbingFromVertices vertices or more are searched, not scanned (the Model's
// geometry::HullSearch): GJK's support points and the certificate's lower bound by hill
// climbing on the vertex graph, the exact gap by the triangles' bounding-volume hierarchy.
// Each gives the scan's answer (ties included), at a cost that hardly grows with the hull;
// below that size the scans, which are as fast there, stay.
//
// A GapQuery is a trajectory's workspace (it lives in its State): Bullet's GJK keeps its last
// separating axis as the next query's first guess. The shapes it measures are the Model's.
class HullSupportShape;

class GapQuery {
 public:
  static constexpr size_t kClimbingFromVertices = 64;

  GapQuery(const btConvexShape& particle, double bubble_radius_m);  // GJK alone (the sphere)
  // Certified, for the polyhedron `hull` (body frame, kept by reference) with Bullet margin
  // margin_m; searched through `search` (kept by reference) when given and the hull has at
  // least `climbing_from` vertices (tests lower it to check the search on small hulls).
  GapQuery(const btConvexShape& particle, double bubble_radius_m, const Shape& hull,
           double margin_m, const geometry::HullSearch* search = nullptr,
           size_t climbing_from = kClimbingFromVertices);
  ~GapQuery();
  Gap operator()(const btTransform& particle_pose);
  long exact_fallbacks() const { return fallbacks_; }  // answers GJK did not certify

 private:
  Gap exact(const btTransform& pose) const;
  double lowest_vertex(const Eigen::Vector3d& n_body) const;  // min over the hull of n.v

  const Shape* hull_ = nullptr;
  const geometry::HullSearch* search_ = nullptr;  // null: scan the hull
  std::unique_ptr<HullSupportShape> support_;     // GJK's particle when searching
  double margin_m_ = 0, bubble_radius_m_ = 0;
  long fallbacks_ = 0;
  btSphereShape bubble_;
  btVoronoiSimplexSolver simplex_;
  btGjkEpaPenetrationDepthSolver epa_;
  btGjkPairDetector detector_;
};

}  // namespace bubbledem
