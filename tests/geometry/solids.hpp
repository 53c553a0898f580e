#pragma once
// Reference solids for the geometry tests, and a scratch directory for mesh files.
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "geometry/convex_hull.hpp"
#include "geometry/mesh.hpp"

namespace solids {

namespace geo = bubbledem::geometry;
using Eigen::Vector3d;

inline std::vector<Vector3d> box_points(double a, double b, double c) {
  std::vector<Vector3d> p;
  for (int i = 0; i < 8; ++i)
    p.emplace_back((i & 1 ? 0.5 : -0.5) * a, (i & 2 ? 0.5 : -0.5) * b, (i & 4 ? 0.5 : -0.5) * c);
  return p;
}

// Regular tetrahedron of edge 2 sqrt(2) (alternate corners of the cube [-1,1]^3).
inline std::vector<Vector3d> tetrahedron_points() {
  return {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
}

inline std::vector<Vector3d> octahedron_points() {
  return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}

// Regular icosahedron of edge 2: cyclic permutations of (0, +-1, +-phi).
inline std::vector<Vector3d> icosahedron_points() {
  const double phi = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vector3d> p;
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      p.emplace_back(0, s, t * phi);
      p.emplace_back(s, t * phi, 0);
      p.emplace_back(t * phi, 0, s);
    }
  return p;
}

inline geo::TriangleMesh hull(const std::vector<Vector3d>& p) { return geo::convex_hull(p, "test"); }

// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("bubbledem-geometry-" + tag + "-" + std::to_string(std::rand()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name, const std::string& text) const {
    const auto p = path / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
};

inline std::string source_path(const std::string& rel) {
  return std::string(BUBBLEDEM_SOURCE_DIR) + "/" + rel;
}

}  // namespace solids
