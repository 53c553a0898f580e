#pragma once
// The compiled model of one case (docs/model.md section 8; DESIGN.md "compile -> Model"):
// everything about a particle and its bubble that does not change along a trajectory, built
// once from (Params, Shape) and shared, read-only, by every trajectory of the case and by
// every thread that runs one. What changes along a trajectory is its State (state.hpp).
#include <Eigen/Geometry>
#include <memory>

#include "bubbledem/geometry/hull_search.hpp"
#include "bubbledem/params.hpp"
#include "bubbledem/physics/flow_field.hpp"
#include "bubbledem/shape.hpp"

class btConvexShape;  // Bullet's, opaque here

namespace bubbledem {

class FilmLaw;         // physics/film/film_law.hpp
class ContactLineLaw;  // physics/film/film_law.hpp

struct Model {
  Params params;    // validated: the chemistry filled in (resolve_chemistry)
  Derived derived;  // the derived constants (R, R*, m, h_L, h_crit, ...)
  std::shared_ptr<const Shape> shape;
  Eigen::Quaterniond release_orientation;  // body -> world at release (posture or quaternion)
  Eigen::Vector3d inertia_local_kg_m2;     // principal moments of inertia
  // The laws the settings chose (film.model, tpcl.model), each with its precomputed tables.
  std::shared_ptr<const FilmLaw> film_law;
  std::shared_ptr<const ContactLineLaw> contact_line_law;
  // Bullet's collision shape: the exact hull (margin 0), the hull rounded by the film law's
  // margin (r_e under film.model = "surface"), or a btSphereShape. Only its const queries are used.
  std::shared_ptr<const btConvexShape> collision_shape;
  // A polyhedron's search structures for the gap query (gap.hpp), else null.
  std::shared_ptr<const geometry::HullSearch> hull_search;
  // The margin GJK measures with: the film law's (r_e under the surface model), else 0.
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
