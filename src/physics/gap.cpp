#include "physics/gap_query.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/closest_point.hpp"
#include "physics/hull_support.hpp"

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

Eigen::Matrix3d rotation_of(const btTransform& pose) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = pose.getBasis()[i][j];
  return R;
}

namespace {
constexpr double kCertifiedTo_m = 1e-11;  // 0.01 nm

Eigen::Vector3d origin_of(const btTransform& pose) {
  const btVector3& o = pose.getOrigin();
  return {o.x(), o.y(), o.z()};
}
}  // namespace

GapQuery::GapQuery(const btConvexShape& particle, double bubble_radius_m)
    : bubble_radius_m_(bubble_radius_m),
      bubble_(bubble_radius_m),
      detector_(&particle, &bubble_, &simplex_, &epa_) {}

namespace {
// The search to use: none for hulls too small to gain from it.
const geometry::HullSearch* search_for(const Shape& hull, const geometry::HullSearch* search,
                                       size_t climbing_from) {
  return hull.vertices_m.size() >= climbing_from ? search : nullptr;
}
}  // namespace

GapQuery::GapQuery(const btConvexShape& particle, double bubble_radius_m, const Shape& hull,
                   double margin_m, const geometry::HullSearch* search, size_t climbing_from)
    : hull_(&hull),
      search_(search_for(hull, search, climbing_from)),
      support_(search_ ? std::make_unique<HullSupportShape>(hull, search_->graph, margin_m)
                       : nullptr),
      margin_m_(margin_m),
      bubble_radius_m_(bubble_radius_m),
      bubble_(bubble_radius_m),
      detector_(support_ ? support_.get() : &particle, &bubble_, &simplex_, &epa_) {}

GapQuery::~GapQuery() = default;

// The closest point over the hull's triangles (the bubble centre o lies outside the hull):
// the first of the least squared distances, by the search's hierarchy or a scan.
Gap GapQuery::exact(const btTransform& pose) const {
  Eigen::Matrix3d R = rotation_of(pose);
  Eigen::Vector3d x = origin_of(pose), o = -R.transpose() * x;  // o in the body frame
  const auto& v = hull_->vertices_m;
  const auto& tri = hull_->triangles;
  auto closest_on = [&](int i) {
    return geometry::closest_on_triangle(o, v[tri[i][0]], v[tri[i][1]], v[tri[i][2]]);
  };
  auto squared = [&](int i) { return (closest_on(i) - o).squaredNorm(); };
  double best = std::numeric_limits<double>::infinity();
  int best_i = 0;
  if (search_) {
    std::tie(best, best_i) = search_->triangles.nearest(o, squared, [](double d2) { return d2; });
  } else {
    for (int i = 0; i < static_cast<int>(tri.size()); ++i) {
      double d = squared(i);
      if (d < best) best = d, best_i = i;
    }
  }
  Eigen::Vector3d closest = closest_on(best_i);
  double d = std::sqrt(best);
  Gap g;
  g.n = R * ((closest - o) / d);
  g.h_m = d - margin_m_ - bubble_radius_m_;
  g.c = x + R * closest - margin_m_ * g.n;
  return g;
}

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
  if (!hull_) return g;
  // The certificate: the core distance d against the lower bound L along GJK's normal.
  Eigen::Matrix3d R = rotation_of(pose);
  Eigen::Vector3d n_body = R.transpose() * g.n;
  double lower = lowest_vertex(n_body) + g.n.dot(origin_of(pose));
  double d = g.h_m + margin_m_ + bubble_radius_m_;
  if (d - lower <= kCertifiedTo_m) return g;
  ++fallbacks_;
  return exact(pose);
}

double GapQuery::lowest_vertex(const Eigen::Vector3d& n_body) const {
  const auto& v = hull_->vertices_m;
  if (support_) {
    const auto& graph = search_->graph;
    int at = graph.climb(graph.start_for(-n_body.x(), -n_body.y(), -n_body.z()),
                         [&](int i) { return -n_body.dot(v[i]); });
    return n_body.dot(v[at]);
  }
  double lower = std::numeric_limits<double>::infinity();
  for (const auto& p : v) lower = std::min(lower, n_body.dot(p));
  return lower;
}

}  // namespace bubbledem
