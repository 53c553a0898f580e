#pragma once
// The compiled model of one case (docs/model.md section 8; DESIGN.md "compile -> Model"):
// everything about a particle and its bubble that does not change along a trajectory, built
// once from (Params, Shape) and shared, read-only, by every trajectory of the case and by
// every thread that runs one. What changes along a trajectory is its State (state.hpp).
#include <BulletCollision/CollisionShapes/btConvexShape.h>

#include <Eigen/Geometry>
#include <memory>

#include "bubbledem/geometry/hull_search.hpp"
#include "bubbledem/params.hpp"
#include "bubbledem/physics/flow_field.hpp"
#include "bubbledem/physics/surface_geometry.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

struct Model {
  Params params;    // validated: the chemistry filled in (resolve_chemistry)
  Derived derived;  // the derived constants (R, R*, m, h_L, h_crit, ...)
  std::shared_ptr<const Shape> shape;
  Eigen::Quaterniond release_orientation;  // body -> world at release (posture or quaternion)
  Eigen::Vector3d inertia_local_kg_m2;     // principal moments of inertia
  // Bullet's collision shape: the exact hull (margin 0), the hull rounded by r_e (film.model =
  // "surface"), or a btSphereShape. Only its const queries are used.
  std::shared_ptr<const btConvexShape> collision_shape;
  // A polyhedron's search structures for the gap query (gap.hpp), else null.
  std::shared_ptr<const geometry::HullSearch> hull_search;
  // film.model = "surface" and a polyhedron: the rounded hull's geometry (else null).
  std::shared_ptr<const SurfaceGeometry> surface;
  // The margin GJK measures with: r_e under the surface model, else 0.
  double collision_margin_m = 0;
  // The liquid's flow past the bubble (flow.model, docs/flow.md): null in quiescent liquid (the
  // paper's), else the field in units of the rise velocity U and the bubble radius R_b.
  std::shared_ptr<const AxisymmetricFlow> flow;
  double rise_velocity_m_s = 0;  // U (0 without a flow)

  double circumscribed_radius_m() const { return shape->circumscribed_radius_m; }
};

// Validates p (validate: every key's range and the cross-key checks), resolves the chemistry
// (a contact angle without its chemistry is refused), derives the constants, builds the flow
// (refused as check_flow refuses it) and the collision shape and the surface geometry. Throws
// InputError naming the key.
Model compile(const Params& p, const Shape& shape);

// The release orientation: release.orientation_quat when given, identity for the sphere,
// else the default posture release.posture.
Eigen::Quaterniond release_orientation(const Params& p, const Shape& shape);

}  // namespace bubbledem
