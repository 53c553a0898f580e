#include "bubbledem/physics/model.hpp"

#include <BulletCollision/CollisionShapes/btConvexShape.h>

#include "bubbledem/geometry/postures.hpp"
#include "bubbledem/physics/flow_fields.hpp"
#include "bubbledem/physics/gap.hpp"
#include "physics/film/film_law.hpp"

namespace bubbledem {

Eigen::Quaterniond release_orientation(const Params& p, const Shape& shape) {
  if (p.release_orientation_wxyz) {
    const auto& q = *p.release_orientation_wxyz;
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }
  if (shape.is_sphere) return Eigen::Quaterniond::Identity();
  return geometry::default_postures().at(p.posture);
}

Model compile(const Params& params, const Shape& shape) {
  validate(params);  // every key's range and the cross-key checks (params.hpp), as a file's
  Model m;
  m.params = params;
  resolve_chemistry(m.params);
  const Params& p = m.params;
  m.derived = derive(p, shape.equivalent_radius_m);
  m.flow = make_flow(p);
  if (m.flow) {
    m.rise_velocity_m_s = rise_velocity_m_s(p);
    // The liquid carries the particle at up to ~1.5 U (potential flow at the equator).
    m.derived.runaway_speed_m_s += 10 * m.rise_velocity_m_s;
  }
  m.shape = std::make_shared<const Shape>(shape);
  m.release_orientation = release_orientation(p, shape);
  // Exact mass and principal inertia from the polyhedron, never Bullet's bounding-box
  // estimate (calculateLocalInertia). The surface film model's particle is the hull rounded
  // by r_e (docs/surface_model.md); its mass and inertia stay the sharp hull's (r_e << R: a
  // relative change ~ 3 r_e A / V R).
  m.inertia_local_kg_m2 = m.derived.mass_kg * shape.inertia_per_mass_m2;
  m.film_law = make_film_law(p, shape);
  m.contact_line_law = make_contact_line_law(p);
  m.collision_margin_m = m.film_law->collision_margin_m(p);
  m.collision_shape = make_collision_shape(shape, m.collision_margin_m);
  if (!shape.is_sphere)
    m.hull_search = std::make_shared<const geometry::HullSearch>(
        geometry::make_hull_search(shape.vertices_m, shape.triangles));
  return m;
}

}  // namespace bubbledem
