#pragma once
// The body-frame geometry of the rounded hull hull + ball(r_e) that surface element
// integration (sei.hpp) visits, precomputed once per shape (docs/surface_model.md):
//  - faces: the hull's triangles, offset by r_e along their outward normals;
//  - edges: between two triangles of different normals, a cylinder patch of radius r_e
//    about the edge, its normal turning from n1 to n2 (coplanar triangles give none);
//  - vertices: a sphere patch of radius r_e, the normals of its normal cone (the
//    distinct normals of the incident faces, ordered around the cone's axis).
// With r_e = 0 only the faces have area.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "bubbledem/geometry/aabb_tree.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

struct SurfaceGeometry {
  struct Face {
    Eigen::Vector3d a, b, c;  // corners, already offset by r_e n
    Eigen::Vector3d n;        // outward unit normal
    Eigen::Vector3d centroid;
    double radius = 0;        // largest distance from the centroid to a corner
  };
  struct Edge {
    Eigen::Vector3d a, b;     // the edge's end points (on the hull)
    Eigen::Vector3d n1, n2;   // the normals of its two faces
    Eigen::Vector3d turn;     // unit normal to n1 towards n2: n(phi) = cos phi n1 + sin phi turn
    double angle = 0;         // from n1 to n2 (< pi on a convex hull)
  };
  struct Vertex {
    Eigen::Vector3d v;                  // the hull vertex
    Eigen::Vector3d axis;               // unit mean of the cone's normals
    std::vector<Eigen::Vector3d> cone;  // the cone's normals in order around the axis
  };
  double edge_radius_m = 0;
  std::vector<Face> faces;
  std::vector<Edge> edges;
  std::vector<Vertex> vertices;
  // Bounding-volume hierarchies, so that a pose visits only the patches near the bubble
  // (geometry/aabb_tree.hpp): faces by their bounding spheres (centroid, radius), edges by
  // their capsules (the segment and r_e), vertices by their spheres (r_e).
  geometry::AabbTree face_tree, edge_tree, vertex_tree;
};

SurfaceGeometry make_surface_geometry(const Shape& shape, double edge_radius_m);

}  // namespace bubbledem
