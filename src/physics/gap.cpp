#include "bubbledem/physics/gap.hpp"

#include "bubbledem/error.hpp"

namespace bubbledem {

std::unique_ptr<btConvexShape> make_collision_shape(const Shape& shape, double margin_m) {
  if (shape.is_sphere) return std::make_unique<btSphereShape>(shape.equivalent_radius_m);
  auto hull = std::make_unique<btConvexHullShape>();
  for (const auto& v : shape.vertices_m) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
  hull->recalcLocalAabb();
  // Bullet's default margin (0.04 m) would dwarf a 0.1 mm particle; 0 is the exact polyhedron
  // (the paper model). The surface film model passes r_e: GJK then measures the rounded hull
  // hull + ball(r_e), whose edges and vertices are cylinders and spheres of radius r_e.
  hull->setMargin(margin_m);
  return hull;
}

GapQuery::GapQuery(const btConvexShape& particle, double bubble_radius_m)
    : particle_(particle),
      bubble_(bubble_radius_m),
      detector_(&particle_, &bubble_, &simplex_, &epa_) {}

Gap GapQuery::operator()(const btTransform& pose) {
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = pose;
  input.m_transformB.setIdentity();
  btPointCollector result;
  detector_.getClosestPoints(input, result, nullptr);
  if (!result.m_hasResult) throw SimulationError("Bullet's GJK distance query found no result");
  const btVector3& nb = result.m_normalOnBInWorld;  // from the bubble towards the particle
  btVector3 on_particle = result.m_pointInWorld + nb * result.m_distance;
  Gap g;
  g.h_m = result.m_distance;
  g.n = Eigen::Vector3d(nb.x(), nb.y(), nb.z()).normalized();
  g.c = Eigen::Vector3d(on_particle.x(), on_particle.y(), on_particle.z());
  return g;
}

}  // namespace bubbledem
