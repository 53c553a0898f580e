#pragma once
// The particle-bubble gap from Bullet's GJK convex distance query (docs/model.md section 2).
// What a library user sees: the Gap, Bullet's collision shape of a particle and the vector
// converters; the query itself is physics/gap_query.hpp.
#include <LinearMath/btTransform.h>

#include <Eigen/Core>
#include <memory>

#include "bubbledem/shape.hpp"

class btConvexShape;

namespace bubbledem {

// A Bullet pose's rotation (body -> world) as an Eigen matrix.
Eigen::Matrix3d rotation_of(const btTransform& pose);

// Bullet's and Eigen's vectors, one into the other.
inline btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

struct Gap {
  double h_m = 0;         // signed surface distance, negative when overlapping
  Eigen::Vector3d c;      // the particle's closest point (deepest when overlapping), world
  Eigen::Vector3d n;      // unit normal from the bubble centre towards c
};

// Bullet collision shape of a particle: btSphereShape for the sphere, otherwise a
// btConvexHullShape of the principal-frame hull with margin 0 (the exact polyhedron), or
// margin r_e (the hull rounded by a ball of radius r_e: film.model = "surface").
std::unique_ptr<btConvexShape> make_collision_shape(const Shape& shape, double margin_m = 0);

}  // namespace bubbledem
