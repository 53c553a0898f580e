// Benchmark (issue 15): the convex hull of ~10^6 points by the project's hull (Debian's Qhull,
// geometry::convex_hull) and by its former own Quickhull (tools/quickhull_hull.cpp) side by
// side in one run, on the same inputs.
//   build/bench_convex_hull [--repeat N]
// Inputs: 10^6 normal random points (a few hundred on the hull) and a UV sphere of
// 2000 x 499 + 2 = 998002 points (all on the hull, its quads planar in theory). Prints the
// best wall time of N runs (default 3) of each hull and its vertex/triangle counts, volume
// and area (they agree to round-off). Figures quoted in docs/shapes.md ("The convex hull:
// Qhull").
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geometry/convex_hull.hpp"
#include "geometry/mass_properties.hpp"
#include "quickhull_hull.hpp"

namespace {

using Eigen::Vector3d;
namespace geo = bubbledem::geometry;

std::vector<Vector3d> normal_points(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vector3d> p(static_cast<size_t>(n));
  for (auto& x : p) x = Vector3d(g(rng), g(rng), g(rng));
  return p;
}

std::vector<Vector3d> uv_sphere_points(int nu, int nv) {
  std::vector<Vector3d> p = {{0, 0, 1}, {0, 0, -1}};
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = std::numbers::pi * j / nv, ph = 2 * std::numbers::pi * i / nu;
      p.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  return p;
}

using Hull = std::function<geo::TriangleMesh(const std::vector<Vector3d>&, const std::string&)>;

void time_hull(const char* name, const Hull& hull, const std::vector<Vector3d>& pts, int repeat) {
  double best = 1e300;
  geo::TriangleMesh h;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    h = hull(pts, name);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("  %-14s %8.3f s  %7zu vertices %8zu triangles  volume %.15g  area %.15g\n", name, best,
              h.vertices.size(), h.triangles.size(), geo::mass_properties(h).volume, geo::surface_area(h));
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: bench_convex_hull [--repeat N]\n");
      return 2;
    }
  }
  const std::vector<std::pair<std::string, std::vector<Vector3d>>> inputs = {
      {"10^6 normal random points", normal_points(1000000, 3)},
      {"UV sphere 2000 x 499 + 2 (all on the hull)", uv_sphere_points(2000, 500)}};
  std::printf("best of %d runs\n", repeat);
  for (const auto& [what, pts] : inputs) {
    std::printf("%s: %zu points\n", what.c_str(), pts.size());
    time_hull("Quickhull", bubbledem::tools::quickhull_convex_hull, pts, repeat);
    time_hull("Qhull", geo::convex_hull, pts, repeat);
  }
  return 0;
}
