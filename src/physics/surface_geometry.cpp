#include "physics/surface_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace bubbledem {
namespace {

using Eigen::Vector3d;

// Two normals closer than this angle (rad) are the same face plane (a split quad).
constexpr double kSameNormal = 1e-9;

Vector3d normal_of(const Shape& s, const std::array<int, 3>& t) {
  const auto &a = s.vertices_m[t[0]], &b = s.vertices_m[t[1]], &c = s.vertices_m[t[2]];
  return (b - a).cross(c - a).normalized();
}

bool same(const Vector3d& a, const Vector3d& b) { return (a - b).norm() < kSameNormal; }

void add_edges(SurfaceGeometry& g, const Shape& s, const std::vector<Vector3d>& normals) {
  std::map<std::pair<int, int>, int> first;  // undirected edge -> its first triangle
  for (size_t t = 0; t < s.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      int i = s.triangles[t][k], j = s.triangles[t][(k + 1) % 3];
      auto key = std::minmax(i, j);
      auto it = first.find(key);
      if (it == first.end()) {
        first.emplace(key, static_cast<int>(t));
      } else if (!same(normals[it->second], normals[t])) {
        const Vector3d &n1 = normals[it->second], &n2 = normals[t];
        Vector3d turn = (n2 - n1.dot(n2) * n1).normalized();
        g.edges.push_back({s.vertices_m[key.first], s.vertices_m[key.second], n1, n2, turn,
                           std::atan2(n2.dot(turn), n2.dot(n1))});
      }
    }
}

// The normal cone of each vertex: the distinct normals of its faces, sorted by angle about
// the cone's axis (valid because the cone is convex and contains its axis).
void add_vertices(SurfaceGeometry& g, const Shape& s, const std::vector<Vector3d>& normals) {
  std::vector<std::vector<Vector3d>> around(s.vertices_m.size());
  for (size_t t = 0; t < s.triangles.size(); ++t)
    for (int i : s.triangles[t]) {
      auto& list = around[i];
      if (std::none_of(list.begin(), list.end(), [&](const Vector3d& n) { return same(n, normals[t]); }))
        list.push_back(normals[t]);
    }
  for (size_t i = 0; i < around.size(); ++i) {
    auto& cone = around[i];
    if (cone.size() < 3) continue;  // not a corner of the hull
    Vector3d axis = Vector3d::Zero();
    for (const auto& n : cone) axis += n;
    axis.normalize();
    Vector3d u = (cone[0] - cone[0].dot(axis) * axis).normalized(), w = axis.cross(u);
    std::sort(cone.begin(), cone.end(), [&](const Vector3d& a, const Vector3d& b) {
      return std::atan2(a.dot(w), a.dot(u)) < std::atan2(b.dot(w), b.dot(u));
    });
    g.vertices.push_back({s.vertices_m[i], axis, cone});
  }
}

void add_trees(SurfaceGeometry& g) {
  using Box = geometry::AabbTree::Box;
  const Vector3d r = Vector3d::Constant(g.edge_radius_m);
  std::vector<Box> boxes;
  for (const auto& f : g.faces)
    boxes.emplace_back(f.centroid - Vector3d::Constant(f.radius), f.centroid + Vector3d::Constant(f.radius));
  g.face_tree = geometry::AabbTree(boxes);
  boxes.clear();
  for (const auto& e : g.edges) boxes.emplace_back(e.a.cwiseMin(e.b) - r, e.a.cwiseMax(e.b) + r);
  g.edge_tree = geometry::AabbTree(boxes);
  boxes.clear();
  for (const auto& v : g.vertices) boxes.emplace_back(v.v - r, v.v + r);
  g.vertex_tree = geometry::AabbTree(boxes);
}

}  // namespace

SurfaceGeometry make_surface_geometry(const Shape& s, double r_e) {
  SurfaceGeometry g;
  g.edge_radius_m = r_e;
  std::vector<Vector3d> normals;
  for (const auto& t : s.triangles) normals.push_back(normal_of(s, t));
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    Vector3d off = r_e * normals[t];
    SurfaceGeometry::Face f{s.vertices_m[s.triangles[t][0]] + off,
                            s.vertices_m[s.triangles[t][1]] + off,
                            s.vertices_m[s.triangles[t][2]] + off, normals[t], Vector3d::Zero(), 0};
    f.centroid = (f.a + f.b + f.c) / 3;
    f.radius = std::max({(f.a - f.centroid).norm(), (f.b - f.centroid).norm(),
                         (f.c - f.centroid).norm()});
    g.faces.push_back(f);
  }
  if (r_e > 0) {
    add_edges(g, s, normals);
    add_vertices(g, s, normals);
  }
  add_trees(g);
  return g;
}

}  // namespace bubbledem
