#pragma once
// Quadrature rules for patches whose gap to the bubble depends on one radius about an axis
// (docs/surface_model.md, section 2): a flat triangle (the distance from the perpendicular's
// foot) and a sphere patch, a rounded vertex (the polar angle from the direction to the
// bubble centre). Both reduce surface element integration over the patch to one integral
// over the gap. The flat triangle:
//
// Over a plane at distance D from the sphere centre o, a point at distance rho from the foot
// F of the perpendicular from o is at r = sqrt(D^2 + rho^2) from o and at gap h = r - R_b;
// its facing weight is w = D / r and its direction from o is m = (D nu + rho e_rho) / r,
// nu = (F - o) / D. Everything depends on rho alone but e_rho, and rho drho = r dh, so
// in polar coordinates about F
//   integral of k(h) w dA   = integral dh  D k(h) Theta(rho)
//   integral of k(h) w m dA = integral dh (D / r) k(h) (D Theta(rho) nu + rho V(rho)),
// where Theta(rho) is the angle of the circle of radius rho about F inside the triangle and
// V(rho) the integral of e_rho over it: both in closed form, from the triangle's three
// signed fans (F, P, Q) (each the wedge of angles [lo, hi] about F cut by the line PQ at
// distance d: the arc |angle from PQ's normal| >= arccos(d / rho)).
//
// The gap integral runs from the triangle's smallest gap to its largest (or the kernel's
// range), in panels that end at every kink of Theta (the gaps of the fans' lines and of the
// corners), at the caller's breaks (cut-off, ranges) and at every factor 8 of the gap (the
// kernels go as powers of h); each panel has 8 Gauss-Legendre points in the variable u with
// ln h = ln h_a + ln(h_b / h_a)(1 - cos pi u) / 2 (in h itself where h_a <= 0): in ln h the
// powers of h are smooth, and the cosine absorbs Theta's square-root kinks at the ends.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace bubbledem {

struct GapNode {
  double h_m = 0;                                // the gap at the node
  double scalar_m2 = 0;                          // weight of k(h) in the integral of k w dA
  Eigen::Vector3d vector_m2 = Eigen::Vector3d::Zero();  // ... of k(h) in that of k w m dA
};

struct FlatTriangle {
  Eigen::Vector3d a, b, c, n;  // corners and the outward unit normal (the frame of o)
};

// A sphere patch: the points centre + radius n for the unit normals n in the convex cone
// spanned by `cone` (in order around it): a rounded vertex.
struct SpherePatch {
  Eigen::Vector3d centre;
  double radius = 0;
  std::vector<Eigen::Vector3d> cone;
};

// Appends the rule's nodes for the triangle facing the sphere (centre o, radius R_b) for
// gaps from h_min, the triangle's smallest (that of its point closest to o), up to h_max;
// `breaks` are gaps where the caller's kernels kink or end. The triangle must face the
// sphere (n.(a - o) < 0).
void flat_triangle_nodes(const FlatTriangle& t, const Eigen::Vector3d& o, double R_b,
                         double h_min, double h_max, const std::vector<double>& breaks,
                         std::vector<GapNode>& out);

// The same for a sphere patch, whose gap depends only on the polar angle psi of the normal
// from the direction u0 towards o: r^2 = D^2 + r_e^2 - 2 r_e D cos psi, D = |o - centre|,
// dA = (r_e / D) r dh dchi, w = (D cos psi - r_e) / r, m = ((r_e cos psi - D) u0 +
// r_e sin psi e_chi) / r. Theta and V come from the cone's signed spherical fans (u0, c_i,
// c_i+1): at polar angle psi a fan keeps the azimuths at least arccos(tan delta cot psi)
// from its great circle's nearest point (delta that circle's distance from u0; the gnomonic
// image of the flat rule's d / rho). Returns false (appending nothing) for a cone of fewer
// than three normals.
bool sphere_patch_nodes(const SpherePatch& s, const Eigen::Vector3d& o, double R_b, double h_max,
                        const std::vector<double>& breaks, std::vector<GapNode>& out);

// A cylinder patch: the points a + s e + radius n(phi), s in [0, length], with the normal
// n(phi) = cos phi n1 + sin phi b turning from n1 (phi = 0) to n2 (phi = angle < pi): a
// rounded edge. e, n1 and b are orthonormal.
struct CylinderPatch {
  Eigen::Vector3d a, e, n1, b;
  double length = 0, radius = 0, angle = 0;
};

// The same for a cylinder patch. With sigma the position along the axis from the foot of o
// on it, q the axis's distance from o and psi the normal's angle from the direction u0
// towards o, r^2 = sigma^2 + (q - r_e)^2 + eta^2, eta = 2 sqrt(r_e q) sin(psi / 2): in the
// plane (sigma, eta) the gap depends on the radius alone, and the patch is a rectangle
// (sigma between the edge's ends, psi between the normals' and the facing limit
// cos psi = r_e / q). With dA = r_e dsigma dpsi = sqrt(r_e / q) dsigma deta / cos(psi / 2)
// and, in polar coordinates (rho, chi) there, rho drho = r dh:
//   integral of k w dA   = integral dh k(h) integral dchi G(eta),
//   integral of k w m dA = integral dh (k(h) / r) integral dchi G(eta) (sigma e +
//                          (r_e cos psi - q) u0 + r_e sin psi v0),
// G = sqrt(r_e / q) (q cos psi - r_e) / cos(psi / 2), cos psi = 1 - eta^2 / (2 r_e q),
// over the arcs of the circle of radius rho inside the rectangle (cut side by side). G is
// a series in x = eta^2 / (4 r_e q) < 1/2 (that of (1 - x)^(-1/2)), and the arcs' integrals
// of sin^2k chi follow in closed form from their ends; where that recurrence would lose
// precision (circles much wider than the facing strip) the arcs get Gauss-Legendre points.
void cylinder_patch_nodes(const CylinderPatch& c, const Eigen::Vector3d& o, double R_b,
                          double h_max, const std::vector<double>& breaks,
                          std::vector<GapNode>& out);

}  // namespace bubbledem
