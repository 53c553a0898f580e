#pragma once
// Exact mass properties of a closed triangle mesh, per unit density.
#include <Eigen/Core>

#include "geometry/mesh.hpp"

namespace bubbledem::geometry {

struct MassProperties {
  double volume = 0;                                   // = mass at unit density
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // centre of mass
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // about the centroid, unit density
};

// Sum over signed tetrahedra (reference point, triangle): exact for any closed,
// consistently outward-oriented mesh, convex or not.
MassProperties mass_properties(const TriangleMesh& mesh);

double surface_area(const TriangleMesh& mesh);

// Sphericity pi^(1/3) (6V)^(2/3) / A (Wadell).
double sphericity(double volume, double area);

// Diameter of the sphere of volume V: (6V/pi)^(1/3).
double equivalent_diameter(double volume);

}  // namespace bubbledem::geometry
