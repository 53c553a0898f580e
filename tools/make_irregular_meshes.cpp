// Rebuilds assets/meshes/irregular-a.obj ... irregular-f.obj, deterministically.
//
//   build/make_irregular_meshes [OUTDIR]     (default: the source tree's assets/meshes)
//
// Recipe (docs/shapes.md): each particle is a crystal-like "habit" - the intersection of
//   * k side planes whose normals lie near the xy-plane (a k-sided prism, jittered),
//   * a few terminating planes per end, tilted 5..40 deg from +-z (oblique ends),
//   * random "chip" planes (uniform random normals) that break edges and corners,
// all with seeded pseudo-random jitter (std::mt19937_64, whose output sequence the C++
// standard fixes; uniform numbers are built from its raw bits, not std::uniform_*).
// The base solid P0 is then stretched, x' = diag(t^ex, t^ey, t^ez) x: (0,0,1) prismatic,
// (0,0,-1) platy, and mixtures for blades. An affine stretch keeps every face planar and every
// edge sharp. A bisection on t in [1, t_max] hits the target sphericity to 1e-7. The result
// is moved to its principal frame (centre of mass at the origin, x = longest principal
// axis), scaled to volume-equivalent diameter 100 um, and written with 6 decimals.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "geometry/convex_hull.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh.hpp"
#include "geometry/principal_hull.hpp"

namespace geo = bubbledem::geometry;
using Eigen::Vector3d;

namespace {

struct Habit {
  const char* name;
  const char* description;
  double target_sphericity;
  uint64_t seed;
  int sides;                 // side planes of the prism
  int end_planes;            // terminating planes at each end
  int chips;                 // random edge/corner cuts
  double chip_depth;         // chip plane distance from the centre (side planes are at ~1)
  Vector3d stretch_exponent; // x' = t^e x per axis
  double t_max;
};

// The six particles, in the order of docs/model.md section 7 (sphericity decreasing).
const Habit kHabits[] = {
    {"irregular-a", "stubby pentagonal prism, chipped", 0.856, 101, 5, 2, 10, 0.86, {0, 0, 1}, 4},
    {"irregular-b", "thick tabular plate, hexagonal outline", 0.833, 202, 6, 2, 6, 0.90, {0, 0, -1}, 4},
    {"irregular-c", "rhombic prism (diaspore-like), elongated", 0.826, 303, 4, 2, 6, 0.92, {0, 0, 1}, 5},
    {"irregular-d", "blade: elongated and flattened", 0.799, 404, 6, 1, 6, 0.92, {0.5, 0, -0.5}, 6},
    {"irregular-e", "long heptagonal prism, oblique ends", 0.798, 505, 7, 1, 4, 0.93, {0, 0, 1}, 6},
    {"irregular-f", "thin platy slab, pentagonal outline", 0.746, 606, 5, 2, 6, 0.90, {0.25, 0, -1}, 8},
};

class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {  // 53 random bits -> [0, 1)
    return lo + (hi - lo) * double(engine_() >> 11) * 0x1.0p-53;
  }

 private:
  std::mt19937_64 engine_;
};

struct Plane {
  Vector3d n;  // unit outward normal
  double d;    // n.x <= d, d > 0
};

Vector3d from_angles(double polar, double azimuth) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth), std::cos(polar)};
}

std::vector<Plane> habit_planes(const Habit& h) {
  Random rng(h.seed);
  const double pi = std::numbers::pi;
  std::vector<Plane> planes;
  const double phase = rng.uniform(0, 2 * pi);
  for (int i = 0; i < h.sides; ++i) {
    const double az = phase + 2 * pi * (i + rng.uniform(-0.2, 0.2)) / h.sides;
    planes.push_back({from_angles(pi / 2 + rng.uniform(-0.12, 0.12), az), rng.uniform(0.85, 1.1)});
  }
  for (double end : {1.0, -1.0})
    for (int i = 0; i < h.end_planes; ++i) {
      const double tilt = rng.uniform(5, 40) * pi / 180;
      planes.push_back({from_angles(end > 0 ? tilt : pi - tilt, rng.uniform(0, 2 * pi)),
                        rng.uniform(0.9, 1.15)});
    }
  for (int i = 0; i < h.chips; ++i) {
    const double polar = std::acos(rng.uniform(-1, 1));  // uniform on the sphere
    planes.push_back({from_angles(polar, rng.uniform(0, 2 * pi)),
                      h.chip_depth * rng.uniform(0.95, 1.1)});
  }
  return planes;
}

// The faces as planar polygons: the hull's vertices lying on each plane, ordered
// counter-clockwise about its outward normal; the triangles become their fans.
void set_polygons(geo::TriangleMesh& solid, const std::vector<Plane>& planes) {
  solid.polygons.clear();
  solid.triangles.clear();
  for (const auto& p : planes) {
    std::vector<int> loop;
    Vector3d centre = Vector3d::Zero();
    for (int i = 0; i < int(solid.vertices.size()); ++i)
      if (std::abs(p.n.dot(solid.vertices[i]) - p.d) < 1e-9) loop.push_back(i), centre += solid.vertices[i];
    if (loop.size() < 3) continue;  // a redundant plane, or one touching a vertex or edge
    centre /= double(loop.size());
    const Vector3d u = (solid.vertices[loop[0]] - centre).normalized(), w = p.n.cross(u);
    auto angle = [&](int i) {
      const Vector3d r = solid.vertices[i] - centre;
      return std::atan2(r.dot(w), r.dot(u));
    };
    std::sort(loop.begin(), loop.end(), [&](int a, int b) { return angle(a) < angle(b); });
    for (size_t i = 1; i + 1 < loop.size(); ++i) solid.triangles.push_back({loop[0], loop[i], loop[i + 1]});
    solid.polygons.push_back(std::move(loop));
  }
}

// Intersection of half-spaces n.x <= d (d > 0) by polar duality: the dual points n/d have a
// convex hull whose faces m.y = e correspond one-to-one to the vertices m/e of the solid.
geo::TriangleMesh intersect_halfspaces(const std::vector<Plane>& planes) {
  std::vector<Vector3d> dual;
  for (const auto& p : planes) dual.push_back(p.n / p.d);
  const geo::TriangleMesh dual_hull = geo::convex_hull(dual, "dual of the habit planes");
  std::vector<Vector3d> vertices;
  for (const auto& t : dual_hull.triangles) {
    const auto& v = dual_hull.vertices;
    const Vector3d m = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    vertices.push_back(m / m.dot(v[t[0]]));
  }
  geo::TriangleMesh solid = geo::convex_hull(vertices, "habit solid");
  const double hull_area = geo::surface_area(solid);
  set_polygons(solid, planes);
  if (std::abs(geo::surface_area(solid) - hull_area) > 1e-9 * hull_area)
    throw std::runtime_error("the polygon faces do not cover the hull");
  return solid;
}

geo::TriangleMesh stretched(const geo::TriangleMesh& base, const Habit& h, double t) {
  geo::TriangleMesh out = base;
  const Vector3d s(std::pow(t, h.stretch_exponent.x()), std::pow(t, h.stretch_exponent.y()),
                   std::pow(t, h.stretch_exponent.z()));
  for (auto& v : out.vertices) v = v.cwiseProduct(s);
  return out;
}

double sphericity_of(const geo::TriangleMesh& m) {
  return geo::sphericity(geo::mass_properties(m).volume, geo::surface_area(m));
}

// Sphericity falls as the stretch grows: bisect t in [1, t_max] for the target.
double solve_stretch(const geo::TriangleMesh& base, const Habit& h) {
  double lo = 1, hi = h.t_max;
  if (sphericity_of(stretched(base, h, lo)) < h.target_sphericity ||
      sphericity_of(stretched(base, h, hi)) > h.target_sphericity) {
    std::fprintf(stderr, "%s: target sphericity %.3f not bracketed by t in [1, %g] (%.4f, %.4f)\n",
                 h.name, h.target_sphericity, h.t_max, sphericity_of(stretched(base, h, lo)),
                 sphericity_of(stretched(base, h, hi)));
    std::exit(1);
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sphericity_of(stretched(base, h, mid)) > h.target_sphericity ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A canonical order (vertices lexicographic, each face starting at its lowest index, faces
// sorted), so the file does not depend on the hull algorithm's internal order.
void canonicalise(geo::TriangleMesh& m) {
  std::vector<int> order(m.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const auto &p = m.vertices[a], &q = m.vertices[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  });
  std::vector<int> rank(order.size());
  std::vector<Vector3d> vertices;
  for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = int(i), vertices.push_back(m.vertices[order[i]]);
  m.vertices = std::move(vertices);
  for (auto& loop : m.polygons) {
    for (int& i : loop) i = rank[i];
    std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  }
  std::sort(m.polygons.begin(), m.polygons.end());
  m.triangles.clear();
  for (const auto& loop : m.polygons)
    for (size_t i = 1; i + 1 < loop.size(); ++i) m.triangles.push_back({loop[0], loop[i], loop[i + 1]});
}

void build(const Habit& h, const std::string& outdir) {
  const geo::TriangleMesh base = intersect_halfspaces(habit_planes(h));
  const double t = solve_stretch(base, h);
  geo::TriangleMesh mesh = geo::to_principal_frame(stretched(base, h, t));
  geo::scale_mesh(mesh, geo::scale_to_diameter(geo::mass_properties(mesh).volume, 100.0));
  canonicalise(mesh);
  char line[256];
  std::snprintf(line, sizeof line, "habit: %s; seed %llu; stretch t = %.6f; sphericity %.4f",
                h.description, (unsigned long long)h.seed, t, sphericity_of(mesh));
  const std::string path = outdir + "/" + h.name + ".obj";
  geo::write_obj(path, mesh,
                 {std::string(h.name) + ": bubbledem irregular particle (convex polyhedron)",
                  "units: micrometres; volume-equivalent diameter 100 um; centre of mass at the "
                  "origin, principal axes along x, y, z (ascending moments)",
                  line, "rebuilt by tools/make_irregular_meshes.cpp (see docs/shapes.md)"});
  std::printf("%s  %-44s t=%.4f  vertices=%zu faces=%zu  sphericity=%.4f\n", path.c_str(),
              h.description, t, mesh.vertices.size(), mesh.polygons.size(), sphericity_of(mesh));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string outdir = argc > 1 ? argv[1] : BUBBLEDEM_ASSET_DIR;
  try {
    for (const auto& h : kHabits) build(h, outdir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_irregular_meshes: %s\n", e.what());
    return 1;
  }
  return 0;
}
