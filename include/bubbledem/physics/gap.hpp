#pragma once
// The particle-bubble gap from Bullet's GJK convex distance query (MODEL.md section 2).
#include <btBulletCollisionCommon.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <Eigen/Core>
#include <memory>

#include "bubbledem/shape.hpp"

namespace bubbledem {

struct Gap {
  double h_m = 0;         // signed surface distance, negative when overlapping
  Eigen::Vector3d c;      // the particle's closest point (deepest when overlapping), world
  Eigen::Vector3d n;      // unit normal from the bubble centre towards c
};

// Bullet collision shape of a particle: btSphereShape for the sphere, otherwise a
// btConvexHullShape of the principal-frame hull with margin 0 (the exact polyhedron), or
// margin r_e (the hull rounded by a ball of radius r_e: film.model = "surface").
std::unique_ptr<btConvexShape> make_collision_shape(const Shape& shape, double margin_m = 0);

// The bubble is a btSphereShape at the origin, whose core is a point and whose margin is R_b:
// GJK then works on point-versus-hull distances, which stay exact (no EPA) for any overlap
// short of the bubble centre entering the particle.
class GapQuery {
 public:
  GapQuery(const btConvexShape& particle, double bubble_radius_m);
  Gap operator()(const btTransform& particle_pose);

 private:
  const btConvexShape& particle_;
  btSphereShape bubble_;
  btVoronoiSimplexSolver simplex_;
  btGjkEpaPenetrationDepthSolver epa_;
  btGjkPairDetector detector_;
};

}  // namespace bubbledem
