// Polyhedral mass properties by signed tetrahedra.
//
// Each triangle (a, b, c) and a reference point r span a tetrahedron of signed volume
// det(A)/6, A = [a-r b-r c-r]. Its second-moment (covariance) matrix about r is
//   C = det(A) A C0 A^T,  C0 = [[2,1,1],[1,2,1],[1,1,2]] / 120,
// the covariance of the canonical tetrahedron mapped affinely (J. Blow and A. Binstock,
// "How to find the inertia tensor (or other mass properties) of a 3D solid body represented
// by a triangle mesh", 2004; equivalent to Tonon, J. Math. Stat. 1 (2004) 8-11). Summing the
// signed terms over a closed outward mesh integrates over the solid (divergence theorem).
// Shifted to the centroid c: C_c = C - V (c-r)(c-r)^T; inertia I = tr(C_c) 1 - C_c.
#include "geometry/mass_properties.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace bubbledem::geometry {
namespace {

Eigen::Vector3d mean_vertex(const TriangleMesh& mesh) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.vertices) r += p;
  return mesh.vertices.empty() ? r : Eigen::Vector3d(r / double(mesh.vertices.size()));
}

}  // namespace

MassProperties mass_properties(const TriangleMesh& mesh) {
  // Taking r at the mean vertex keeps the sums well conditioned for meshes far from the origin.
  const Eigen::Vector3d r = mean_vertex(mesh);
  Eigen::Matrix3d c0;
  c0 << 2, 1, 1, 1, 2, 1, 1, 1, 2;
  c0 /= 120.0;
  double six_v = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();  // 24 * integral of (x - r)
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();    // integral of (x-r)(x-r)^T
  for (const auto& t : mesh.triangles) {
    Eigen::Matrix3d a;
    a << mesh.vertices[t[0]] - r, mesh.vertices[t[1]] - r, mesh.vertices[t[2]] - r;
    const double det = a.determinant();
    six_v += det;
    first += det * a.rowwise().sum();  // tet centroid (a+b+c)/4, volume det/6
    cov += det * a * c0 * a.transpose();
  }
  MassProperties mp;
  mp.volume = six_v / 6;
  if (mp.volume == 0) return mp;
  const Eigen::Vector3d offset = first / (24 * mp.volume);
  mp.centroid = r + offset;
  const Eigen::Matrix3d cov_c = cov - mp.volume * offset * offset.transpose();
  mp.inertia = cov_c.trace() * Eigen::Matrix3d::Identity() - cov_c;
  return mp;
}

double surface_area(const TriangleMesh& mesh) {
  double twice = 0;
  for (const auto& t : mesh.triangles) {
    const auto& a = mesh.vertices[t[0]];
    twice += (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
  }
  return twice / 2;
}

double sphericity(double volume, double area) {
  return std::cbrt(std::numbers::pi) * std::pow(6 * volume, 2.0 / 3.0) / area;
}

double equivalent_diameter(double volume) { return std::cbrt(6 * volume / std::numbers::pi); }

}  // namespace bubbledem::geometry
