// particle_resistance (bubbledem/physics/stokeslet_resistance.hpp): a Shape posed in the world,
// its surface quadrature at the settings' spacing and at twice it, and the extrapolated R.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/stokeslet_resistance.hpp"

namespace bubbledem {
namespace {

void check(const StokesletSettings& s) {
  if (s.points < 12 || s.max_points < s.points)
    throw InputError(fmt::format("Stokeslet solver: points = {} must be at least 12 and at most max_points = {}",
                                 s.points, s.max_points));
  if (!(s.epsilon_factor > 0) || !(s.grading > 0))
    throw InputError(fmt::format("Stokeslet solver: the regularisation factor ({:g}) and the grading ({:g}) "
                                 "must be positive", s.epsilon_factor, s.grading));
}

// The particle's lowest point must be above the wall.
void check_above(const Shape& shape, const std::vector<Eigen::Vector3d>& world, const Eigen::Vector3d& centre,
                 const SpacingRule& rule) {
  if (!rule.wall_z) return;
  double lowest = centre.z() - shape.equivalent_radius_m;
  if (!shape.is_sphere) {
    lowest = INFINITY;
    for (const auto& v : world) lowest = std::min(lowest, v.z());
  }
  if (!(lowest > *rule.wall_z))
    throw InputError(fmt::format("Stokeslet solver: \"{}\" reaches z = {:g} m, not above the wall at z = {:g} m",
                                 shape.name, lowest, *rule.wall_z));
}

SurfaceQuadrature quadrature(const Shape& shape, const Eigen::Quaterniond& orientation,
                             const Eigen::Vector3d& centre, const SpacingRule& rule) {
  const Eigen::Matrix3d rot = orientation.normalized().toRotationMatrix();
  std::vector<Eigen::Vector3d> world;
  for (const auto& v : shape.vertices_m) world.push_back(rot * v + centre);
  check_above(shape, world, centre, rule);
  if (shape.is_sphere) return sphere_quadrature(centre, shape.equivalent_radius_m, rule);
  return hull_quadrature(world, shape.triangles, rule);
}

StokesletSolve solve_at(const Shape& shape, const Eigen::Quaterniond& orientation, const Eigen::Vector3d& centre,
                        double mu, const StokesletSettings& s, const std::optional<PlaneWall>& wall,
                        double scale) {
  SpacingRule rule;
  rule.background_m = scale * background_spacing(shape.area_m2, s.points);
  rule.grading = scale * s.grading;
  if (wall) rule.wall_z = wall->height;
  rule.max_points = s.max_points;
  const SurfaceQuadrature q = quadrature(shape, orientation, centre, rule);
  return stokeslet_resistance(q, centre, mu, s.epsilon_factor, wall);
}

}  // namespace

ParticleResistance particle_resistance(const Shape& shape, const Eigen::Quaterniond& orientation,
                                       const Eigen::Vector3d& centre, double mu, const StokesletSettings& s,
                                       std::optional<PlaneWall> wall) {
  check(s);
  ParticleResistance r;
  r.fine = solve_at(shape, orientation, centre, mu, s, wall, 1);
  r.matrix = r.fine.matrix;
  if (!s.extrapolate) return r;
  r.coarse = solve_at(shape, orientation, centre, mu, s, wall, 2);
  if (r.coarse->points == r.fine.points) {  // the surface's own triangles: nothing coarser
    r.coarse.reset();
    return r;
  }
  r.matrix = 2 * r.fine.matrix - r.coarse->matrix;  // the first-order error cancelled
  return r;
}

}  // namespace bubbledem
