#pragma once
// Surface element integration (Bhattacharjee & Elimelech 1997) of the plate-plate laws
// (plate_laws.hpp) over the facing surface of the rounded hull (surface_geometry.hpp), and
// the effective radius of the gap for lubrication. docs/surface_model.md derives both.
//
// An element dA at world point p with outward normal n faces the bubble when n.m < 0,
// m = p / |p| (the bubble centre is the origin); its local gap is h = |p| - R_b, and it
// carries the force dF = P(h_s) (-n.m) dA m, h_s = max(h, cut-off): the disjoining pressure
// times the element's area projected on the bubble's local tangent plane. Every dF points
// through the bubble centre, so the torque about the centre of mass x is T = -x x F.
// Flat faces, edge cylinders and vertex spheres are integrated exactly about the axis from
// the bubble centre (the perpendicular's foot on a face, the foot on the edge's axis, the
// direction towards it on a vertex sphere), as one integral over the gap (radial_rule.hpp);
// a face whose gap varies within the tolerance is one degree-2 leaf instead (centroid 3/4,
// corners 1/12 each). An edge whose axis's foot lies beyond its ends (it slopes away from
// the bubble) is split in rectangles instead, which is cheaper there. Only patches that may
// come within the force range h < h_range are visited (bounds: plane distance for faces,
// distance from the bubble centre for edges and vertices). Rule::subdivide splits faces and
// vertex cones in triangles and edge cylinders in rectangles while their gap varies by more
// than refine_fraction of its smallest gap (the tests' independent reference).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "physics/squeeze_film.hpp"
#include "physics/surface_geometry.hpp"

namespace bubbledem {

struct SeiLaws {
  double A_J = 0, K_J = 0;                                // Hamaker, hydrophobic constant
  double eps_r = 78.5, kappa_1_m = 1, psi_p_V = 0, psi_b_V = 0;  // double layer
  double cutoff_m = 0.5e-9;                               // h_s = max(h, cutoff)
  bool van_der_waals = true, double_layer = true, hydrophobic = true;
};

struct SeiSettings {
  double refine_fraction = 0.5;  // split while (h_max - h_min) > this * h_min
  int max_depth = 20;
  // Force range: h < h0 + max(range_gaps h0, range_debye / kappa) with h0 the smallest gap.
  // The 1/h^3 pressures beyond h_c = (1 + range_gaps) h0 carry (h0/h_c)^2 = 0.15 % of a
  // paraboloidal gap's force: the van der Waals and hydrophobic sums are divided by
  // 1 - (h0/h_c)^2, which restores that tail exactly for a paraboloid (as for the
  // lubrication radius); an edge sloping away from a vertex has a longer tail, ~ (h0/h)^1.5:
  // within 1 % of the forces and 1.5 % of R_eff of a range of 60 gaps at random poses, 1 nm
  // to 1 um (the smallest range of 5-gap steps that keeps the forces within 1 %). The double
  // layer beyond carries e^{-7} < 0.1 %.
  double range_gaps = 25, range_debye = 7;
  // Flat faces, edge cylinders and vertex spheres: the exact reduction to one integral over
  // the gap (radial_rule.hpp), or adaptive subdivision (the tests' independent reference).
  enum class Rule { radial, subdivide };
  Rule faces = Rule::radial, edges = Rule::radial, vertices = Rule::radial;
  // The vertex spheres that are easy: wholly beyond the forces' range (nodes of the squeeze
  // film alone), or whose gap varies within a leaf's tolerance (a small normal cone).
  Rule easy_vertices = Rule::radial;
  // The squeeze film's reach beyond the smallest gap (0: no film nodes): its nodes cover the
  // facing surface at local gaps h < h0 + film_range_m (squeeze_film.hpp). Nodes at gaps of
  // film_split_m and more go to SeiResult::film_far (0: none); with film_near_only they are
  // not integrated at all (the range ends at the split or the forces' ranges).
  double film_range_m = 0, film_split_m = 0;
  bool film_near_only = false;
};

struct SeiResult {
  // Per law (van der Waals, double layer, hydrophobic): the integrated force, world frame.
  std::array<Eigen::Vector3d, 3> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero()};
  // The double layer's two terms (psi_p psi_b csch coth, and -(psi_p^2 + psi_b^2) csch^2):
  // their sum is force[1]; they scale differently with the gap.
  std::array<Eigen::Vector3d, 2> double_layer_terms{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // of their sum, about the centre of mass
  // The squeeze film (with settings.film_range_m > 0): the facing surface's nodes up to the
  // gap h_film, and its R_eff there (squeeze_film.hpp).
  std::vector<FilmNode> film, film_far;  // below and beyond settings.film_split_m
  double h_film_m = 0;
  double lubrication_radius_m = 0;
  double h_range_m = 0;
  double h0_m = 0;  // the smallest gap (rounded_hull_gap, at least the cut-off)
  long leaves = 0, evaluations = 0;  // cost counters
};

// The rounded hull's gap to the bubble surface, exactly from its pieces (faces, edges,
// vertices): GJK's answer is accurate to ~1e-4 of the gap on hulls of thousands of vertices,
// and the lubrication radius needs the smallest gap h0 to far better than that.
double rounded_hull_gap(const SurfaceGeometry& g, const Eigen::Matrix3d& rotation,
                        const Eigen::Vector3d& x, double bubble_radius_m);

// The pose: rotation body -> world, centre of mass x (world). The smallest gap
// h0 = max(rounded_hull_gap, cutoff) sets the range.
SeiResult integrate_surface(const SurfaceGeometry& g, const SeiLaws& laws,
                            const Eigen::Matrix3d& rotation, const Eigen::Vector3d& x,
                            double bubble_radius_m, const SeiSettings& settings = {});

}  // namespace bubbledem
