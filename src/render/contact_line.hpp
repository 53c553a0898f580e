#pragma once
// The three-phase contact line as drawn in the paper's Figure 2: where the particle's
// surface crosses the sphere of radius R_b + h_crit (the air-water interface at rupture).
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "bubbledem/shape.hpp"

namespace bubbledem::render {

using Segment = std::array<Eigen::Vector3d, 2>;

// World-space segments of the curve {p on the posed particle surface : |p| = radius_m}.
// Each hull triangle is split into `subdivisions`^2 pieces and the level set |p| - radius
// is traced by marching triangles, so the segments follow the true (curved) intersection.
std::vector<Segment> contact_line(const std::vector<Eigen::Vector3d>& body_vertices,
                                  const std::vector<std::array<int, 3>>& triangles,
                                  const Eigen::Vector3d& x, const Eigen::Quaterniond& q,
                                  double radius_m, int subdivisions = 8);

// The sphere particle's contact line: the circle where the sphere of `particle_radius_m`
// about `centre` meets the sphere of `radius_m` about the origin (empty if they do not meet).
std::vector<Segment> sphere_contact_line(const Eigen::Vector3d& centre, double particle_radius_m,
                                         double radius_m, int segments = 128);

}  // namespace bubbledem::render
