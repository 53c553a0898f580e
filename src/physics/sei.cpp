// Surface element integration's entry points (sei.hpp): the rounded hull's smallest gap, and
// the integration over its faces, edges (sei_edges.cpp) and vertices. The integrator's sums
// are in sei_integrator.cpp, its adaptive subdivision in sei_subdivision.cpp.
#include "physics/sei.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "bubbledem/geometry/closest_point.hpp"
#include "physics/sei_integrator.hpp"
#include "physics/sei_patches.hpp"

namespace bubbledem {

using namespace sei;  // the integrator and its patches (sei_integrator.hpp, sei_patches.hpp)

namespace {

using geometry::closest_on_triangle;

void integrate_faces(Integrator& in, const SurfaceGeometry& g, double R_b,
                     SeiSettings::Rule rule) {
  const Vector3d& o = in.bubble_centre_body();
  in.set_anisotropy(1);
  for (int i : in.near_patches(g.face_tree, R_b)) {
    const auto& f = g.faces[i];
    double side = f.n.dot(f.a - o);  // distance of the bubble centre from the face plane
    if (side >= 0) continue;         // the bubble is behind the face: it does not face it
    // Every point is at least the plane's distance, and the centroid's less the radius, away.
    double far = std::max(-side, (f.centroid - o).norm() - f.radius);
    if (far - R_b > in.h_range()) continue;
    Vector3d low = closest_on_triangle(o, f.a, f.b, f.c);
    if (rule == SeiSettings::Rule::subdivide)
      in.triangle(FacePatch{f.n}, f.a, f.b, f.c, low);
    else
      in.face(FacePatch{f.n}, {f.a, f.b, f.c, f.n}, (low - o).norm() - R_b);
  }
}

// A vertex ball beyond the forces' range, or whose gap varies within a leaf's tolerance: the
// gap at a normal c of its cone exceeds h_low by at most r_e (1 - c . t), t towards the bubble
// centre, and over the cone by at most the largest of its corners' (the cone is narrow where
// this matters; a wide one fails the test anyway).
bool easy(const Integrator& in, const SurfaceGeometry::Vertex& v, const Vector3d& o, double h_low,
          double r_e) {
  if (h_low > in.force_range()) return true;
  const Vector3d t = (o - v.v).normalized();
  double low = 1;
  for (const auto& c : v.cone) low = std::min(low, c.dot(t));
  return r_e * (1 - low) <= in.tolerance(h_low);
}

void integrate_vertices(Integrator& in, const SurfaceGeometry& g, double R_b,
                        SeiSettings::Rule near_rule, SeiSettings::Rule easy_rule) {
  const Vector3d& o = in.bubble_centre_body();
  double r_e = g.edge_radius_m;
  in.set_anisotropy(1);
  for (int i : in.near_patches(g.vertex_tree, R_b)) {
    const auto& v = g.vertices[i];
    const double h_low = (v.v - o).norm() - r_e - R_b;  // its ball's gap
    if (h_low > in.h_range()) continue;
    const auto rule = easy_rule != near_rule && easy(in, v, o, h_low, r_e) ? easy_rule : near_rule;
    if (rule == SeiSettings::Rule::radial && in.sphere_patch({v.v, r_e, v.cone})) continue;
    VertexPatch patch{v.v, r_e};
    Vector3d towards = (o - v.v).normalized();  // the sphere's point nearest the bubble centre
    for (size_t i = 0; i < v.cone.size(); ++i) {
      const Vector3d &c1 = v.cone[i], &c2 = v.cone[(i + 1) % v.cone.size()];
      // Its nearest point on the fan triangle (on the unit sphere: closest chord point, normalised).
      Vector3d low = closest_on_triangle(towards, v.axis, c1, c2).normalized();
      in.triangle(patch, v.axis, c1, c2, low);
    }
  }
}

}  // namespace

double rounded_hull_gap(const SurfaceGeometry& g, const Eigen::Matrix3d& rotation,
                        const Eigen::Vector3d& x, double bubble_radius_m) {
  // The rounded hull is the union of the offset face prisms, the edge capsules and the
  // vertex balls: its distance from the bubble centre is the least of theirs, each found by
  // its hierarchy (a box's distance bounds its patches' from below).
  const Vector3d o = -rotation.transpose() * x;
  const double r_e = g.edge_radius_m;
  auto distance = [](double d2) { return std::sqrt(d2); };
  double d = g.face_tree.nearest(o, [&](int i) {
    const auto& f = g.faces[i];
    return (closest_on_triangle(o, f.a, f.b, f.c) - o).norm();
  }, distance).first;
  d = std::min(d, g.edge_tree.nearest(o, [&](int i) {
    const auto& e = g.edges[i];
    Vector3d ev = e.b - e.a;
    double t = std::clamp((o - e.a).dot(ev) / ev.squaredNorm(), 0.0, 1.0);
    return (e.a + t * ev - o).norm() - r_e;
  }, distance).first);
  d = std::min(d, g.vertex_tree.nearest(o, [&](int i) { return (g.vertices[i].v - o).norm() - r_e; },
                                        distance).first);
  return d - bubble_radius_m;
}

SeiResult integrate_surface(const SurfaceGeometry& g, const SeiLaws& laws,
                            const Eigen::Matrix3d& rotation, const Eigen::Vector3d& x,
                            double bubble_radius_m, const SeiSettings& settings) {
  double h_min_m = rounded_hull_gap(g, rotation, x, bubble_radius_m);
  Integrator in(laws, rotation, x, bubble_radius_m, h_min_m, settings);
  integrate_faces(in, g, bubble_radius_m, settings.faces);
  if (g.edge_radius_m > 0) {
    integrate_edges(in, g, bubble_radius_m, settings.edges);
    integrate_vertices(in, g, bubble_radius_m, settings.vertices, settings.easy_vertices);
  }
  return in.finish();
}

}  // namespace bubbledem
