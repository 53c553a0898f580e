#pragma once
// The 6x6 Stokes resistance of a rigid particle of any convex shape, in free space or beside a
// no-slip plane, by the method of regularized Stokeslets (Cortez 2001; Cortez, Fauci & Medovikov
// 2005; the wall by the regularized image system of Ainley, Durkin, Embid, Boindala & Cortez
// 2008). docs/hydrodynamics.md section 7.
//
// The surface is a set of quadrature points x_k with areas w_k. Each carries an unknown force
// g_k = f(x_k) w_k (the traction times its area) exerted on the liquid; the velocity it makes is
// u(x) = sum_k S_eps(x, x_k) g_k, with S_eps the regularized Stokeslet (or its wall image system)
// over 8 pi mu. Imposing the rigid motion U + Omega x (x_k - c) at every point gives a dense
// 3N x 3N system, solved for the six unit motions with one factorisation; the force and torque on
// the particle are (F, T) = -sum_k (g_k, (x_k - c) x g_k) = -R (U, Omega).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include "bubbledem/physics/sphere_resistance.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

struct SurfaceQuadrature {
  std::vector<Eigen::Vector3d> points;  // on the surface (world frame)
  std::vector<double> weights;          // the areas they stand for, summing to the surface's
  double area() const;
  double spacing() const;  // the mean point spacing sqrt(area / N)
};

// The target point spacing on the surface: `background` everywhere, and near a wall at most
// `grading` times the height above it (the gap's lubrication region resolved at every gap).
struct SpacingRule {
  double background_m = 0;
  std::optional<double> wall_z;  // the plane z = wall_z; none: free space
  double grading = 0.5;
  int max_points = 1 << 30;  // InputError beyond
  double at(const Eigen::Vector3d& x) const;
};

// The surface refined by longest-edge bisection until every triangle's longest edge is at most
// 1.5 times the rule's spacing at its centroid (the surface must lie above the wall); a point
// at each triangle's centroid with its area as weight (the midpoint rule). InputError beyond
// the rule's max_points.
// The analytic sphere (centre, radius) starts from an icosahedron; new vertices are put on the
// sphere, the point is the centroid's projection and the weight its spherical triangle's exact
// area (the weights sum to 4 pi a^2).
SurfaceQuadrature sphere_quadrature(const Eigen::Vector3d& centre, double radius, const SpacingRule& rule);
// A convex hull (world-frame vertices, outward triangles), flat triangles.
SurfaceQuadrature hull_quadrature(const std::vector<Eigen::Vector3d>& vertices,
                                  const std::vector<std::array<int, 3>>& triangles, const SpacingRule& rule);

// The background spacing of `points` on a surface of that area: sqrt(area / points) (the
// bisection then gives one to four times as many points, in steps of two: N is reported).
double background_spacing(double area_m2, int points);

struct StokesletSettings {
  int points = 500;           // sets the background spacing sqrt(area / points); the wall adds more
  double epsilon_factor = 0.6;  // eps_k = this times sqrt(w_k), the point's own spacing
  double grading = 0.35;      // near the wall, spacing <= grading times the height above it
  int max_points = 4000;      // refused beyond (the dense system's memory is 72 N^2 bytes)
  bool extrapolate = true;    // Richardson: 2 R(s) - R(2 s), the method being first order in s
};

// The no-slip plane z = height (normal +z); every point must lie above it.
struct PlaneWall {
  double height = 0;
};

struct StokesletSolve {
  Matrix6d matrix;  // R about the centre, SI (N s/m, N s, N m s)
  int points = 0;   // N
  double seconds = 0;  // assembly, factorisation and the six solves, wall time
  const char* factorisation = "";  // "Cholesky (LLT)" or "LU (partial pivoting)"
};

// R of the rigid surface q (world frame) about centre, for viscosity mu, in free space or
// beside the wall. Point k's blob has eps_k = epsilon_factor sqrt(w_k); a pair's kernel uses
// eps_kl^2 = (eps_k^2 + eps_l^2) / 2, so that the system is symmetric (and R exactly
// reciprocal); Cholesky where it is positive definite to round-off, LU otherwise. Throws
// InputError for an empty quadrature, a non-positive factor or viscosity, or a point on or
// below the wall.
StokesletSolve stokeslet_resistance(const SurfaceQuadrature& q, const Eigen::Vector3d& centre,
                                    double viscosity_Pa_s, double epsilon_factor,
                                    std::optional<PlaneWall> wall = std::nullopt);

struct ParticleResistance {
  Matrix6d matrix;       // extrapolated (or the fine solve's, without extrapolation)
  StokesletSolve fine;   // at the settings' spacing
  std::optional<StokesletSolve> coarse;  // at twice it (extrapolation; none where the coarser
                                         // surface is the same, the icosahedron or the hull itself)
};

// The particle (its centre of mass at centre, body -> world orientation) in free space or beside
// the wall, at the settings. Throws InputError when the surface needs more than max_points.
ParticleResistance particle_resistance(const Shape& shape, const Eigen::Quaterniond& orientation,
                                       const Eigen::Vector3d& centre, double viscosity_Pa_s,
                                       const StokesletSettings& settings,
                                       std::optional<PlaneWall> wall = std::nullopt);

}  // namespace bubbledem
