// The searches that let large hulls cost what small ones do (issue 15) give the brute-force
// answers: hill-climbing support points equal to the scan's (ties included), the certified gap
// through the search equal to the exact gap, the surface model's patches and rounded-hull gap
// through the hierarchies equal to those of a full loop. Every shipped shape (the search
// forced on) and two scanned grains of ~2,000 hull vertices.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bubbledem/geometry/closest_point.hpp"
#include "bubbledem/geometry/hull_search.hpp"
#include "bubbledem/geometry/shape_library.hpp"
#include "physics/gap_query.hpp"
#include "physics/sei.hpp"
#include "physics/surface_geometry.hpp"
#include "bubbledem/shape.hpp"
#include "geometry/grain_fixture.hpp"
#include "physics/sei_fixtures.hpp"

using namespace bubbledem;
using Eigen::Vector3d;

namespace {

constexpr double kDiameter_m = 100e-6, kMargin_m = 2e-6;

std::vector<Shape> test_shapes() {
  std::vector<Shape> shapes;
  for (const auto& name : geometry::shipped_shape_names())
    if (name != "sphere") shapes.push_back(resolve_shape(name, kDiameter_m));
  shapes.push_back(load_mesh_shape(test::grain_path(3, 1.5), kDiameter_m));
  shapes.push_back(load_mesh_shape(test::grain_path(8, 3.0), kDiameter_m));
  return shapes;
}

Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> N;
  return Vector3d(N(rng), N(rng), N(rng)).normalized();
}

Eigen::Quaterniond random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> N;
  return Eigen::Quaterniond(N(rng), N(rng), N(rng), N(rng)).normalized();
}

// The first vertex of greatest d . v, as a linear scan finds it.
int scan_support(const std::vector<Vector3d>& v, const Vector3d& d) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(v.size()); ++i)
    if (d.dot(v[i]) > d.dot(v[best])) best = i;
  return best;
}

// The exact gap by scanning every hull triangle, minus the margin and R_b.
double scanned_gap(const Shape& s, const Eigen::Quaterniond& q, const Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles) {
    Vector3d a = x + q * s.vertices_m[t[0]], b = x + q * s.vertices_m[t[1]],
             c = x + q * s.vertices_m[t[2]];
    best = std::min(best, geometry::closest_on_triangle(Vector3d::Zero(), a, b, c).norm());
  }
  return best - kMargin_m - sei_test::R_b;
}

// A centre at distance R_b + margin + extent + gap along dir, the gap roughly in [-1, 3] um.
Vector3d near_contact(const Shape& s, const Eigen::Quaterniond& q, const Vector3d& dir,
                      double gap_m) {
  double extent = 0;  // the hull's support towards the bubble centre (world origin)
  for (const auto& v : s.vertices_m) extent = std::max(extent, -dir.dot(q * v));
  return dir * (sei_test::R_b + kMargin_m + extent + gap_m);
}

btTransform pose(const Eigen::Quaterniond& q, const Vector3d& x) {
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), btVector3(x.x(), x.y(), x.z()));
}

// Trees whose every box holds the whole scene (a metre across): `within` and `nearest` then
// visit every primitive, which is the full loop.
geometry::AabbTree everything(size_t count) {
  return geometry::AabbTree(std::vector<geometry::AabbTree::Box>(
      count, geometry::AabbTree::Box(Vector3d::Constant(-1), Vector3d::Constant(1))));
}

SurfaceGeometry unpruned(SurfaceGeometry g) {
  g.face_tree = everything(g.faces.size());
  g.edge_tree = everything(g.edges.size());
  g.vertex_tree = everything(g.vertices.size());
  return g;
}

}  // namespace

TEST_CASE("hill climbing on the vertex graph finds the scan's support vertex", "[gap][search]") {
  std::mt19937 rng(5);
  for (const Shape& s : test_shapes()) {
    geometry::HullSearch search = geometry::make_hull_search(s.vertices_m, s.triangles);
    int wrong = 0, wrong_from_zero = 0;
    for (int k = 0; k < 2000; ++k) {
      // Axis directions give ties on the cube; the rest are random.
      Vector3d d = k < 6 ? Vector3d::Unit(k % 3) * (k < 3 ? 1 : -1) : random_unit(rng);
      auto score = [&](int i) { return d.dot(s.vertices_m[i]); };
      int expected = scan_support(s.vertices_m, d);
      wrong += search.graph.climb(search.graph.start_for(d.x(), d.y(), d.z()), score) != expected;
      wrong_from_zero += search.graph.climb(0, score) != expected;
    }
    INFO(s.name << " (" << s.vertices_m.size() << " vertices)");
    CHECK(wrong == 0);
    CHECK(wrong_from_zero == 0);
  }
}

TEST_CASE("the hierarchy's nearest and within equal a scan's", "[gap][search]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  const Shape s = load_mesh_shape(test::grain_path(3, 1.5), kDiameter_m);
  geometry::HullSearch search = geometry::make_hull_search(s.vertices_m, s.triangles);
  const auto& v = s.vertices_m;
  for (int k = 0; k < 300; ++k) {
    Vector3d p = 80e-6 * Vector3d(U(rng), U(rng), U(rng));
    auto squared = [&](int i) {
      const auto& t = s.triangles[i];
      return (geometry::closest_on_triangle(p, v[t[0]], v[t[1]], v[t[2]]) - p).squaredNorm();
    };
    double best = std::numeric_limits<double>::infinity();
    int best_i = -1;
    std::vector<int> expected;
    double radius = 30e-6 * (U(rng) + 1);
    for (int i = 0; i < static_cast<int>(s.triangles.size()); ++i) {
      if (squared(i) < best) best = squared(i), best_i = i;
      const auto& t = s.triangles[i];
      if (geometry::triangle_box(v[t[0]], v[t[1]], v[t[2]]).exteriorDistance(p) <= radius)
        expected.push_back(i);
    }
    auto [value, index] = search.triangles.nearest(p, squared, [](double d2) { return d2; });
    CHECK(index == best_i);
    CHECK(value == best);
    std::vector<int> found;
    search.triangles.within(p, radius, found);
    CHECK(found == expected);
  }
}

TEST_CASE("certified gap through the search: exact at random poses near contact",
          "[gap][search]") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(0, 1);
  for (const Shape& s : test_shapes()) {
    auto hull = make_collision_shape(s, kMargin_m);
    geometry::HullSearch search = geometry::make_hull_search(s.vertices_m, s.triangles);
    GapQuery searched(*hull, sei_test::R_b, s, kMargin_m, &search, 0);  // forced on
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
      Eigen::Quaterniond q = random_rotation(rng);
      Vector3d x = near_contact(s, q, random_unit(rng), 4e-6 * U(rng) - 1e-6);
      worst = std::max(worst, std::abs(searched(pose(q, x)).h_m - scanned_gap(s, q, x)));
    }
    INFO(s.name << " (" << s.vertices_m.size() << " vertices): worst |searched - exact| "
                << worst << " m, uncertified in " << searched.exact_fallbacks() << " of 300");
    CHECK(worst < 1e-11);
  }
}

TEST_CASE("surface model through the hierarchies equals the full loops", "[sei][search]") {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> U(0, 1);
  SeiSettings settings;
  settings.film_range_m = 1e-6;
  for (const Shape& s : test_shapes()) {
    const SurfaceGeometry g = make_surface_geometry(s, sei_test::r_e);
    const SurfaceGeometry full = unpruned(g);
    int differing = 0, poses = 25;
    for (int k = 0; k < poses; ++k) {
      Eigen::Quaterniond q = random_rotation(rng);
      Vector3d x = near_contact(s, q, random_unit(rng), 400e-9 * U(rng) + 5e-9);
      const Eigen::Matrix3d R = q.toRotationMatrix();
      CHECK(rounded_hull_gap(g, R, x, sei_test::R_b) == rounded_hull_gap(full, R, x, sei_test::R_b));
      SeiResult a = integrate_surface(g, sei_test::table2_laws(), R, x, sei_test::R_b, settings);
      SeiResult b = integrate_surface(full, sei_test::table2_laws(), R, x, sei_test::R_b, settings);
      bool same = a.torque == b.torque && a.film.size() == b.film.size() &&
                  a.evaluations == b.evaluations && a.h0_m == b.h0_m;
      for (int law = 0; law < 3; ++law) same = same && a.force[law] == b.force[law];
      differing += !same;
    }
    INFO(s.name << ": " << differing << " of " << poses << " poses differ");
    CHECK(differing == 0);
  }
}

TEST_CASE("easy vertex balls by subdivision: forces within 1e-3 and R_eff within 1e-4 of the radial rule's",
          "[sei][search]") {
  // What the surface model does on hulls of 500 triangles or more (surface_forces.cpp).
  std::mt19937 rng(23);
  const Shape s = load_mesh_shape(test::grain_path(3, 1.5), kDiameter_m);
  const SurfaceGeometry g = make_surface_geometry(s, sei_test::r_e);
  for (double h : {3e-9, 30e-9, 300e-9, 3e-6}) {
    double worst_force = 0, worst_radius = 0;
    for (int k = 0; k < 5; ++k) {
      Eigen::Quaterniond q = random_rotation(rng);
      Vector3d x = near_contact(s, q, random_unit(rng), h);
      const Eigen::Matrix3d R = q.toRotationMatrix();
      x += x.normalized() * (h - rounded_hull_gap(g, R, x, sei_test::R_b));
      SeiSettings radial;  // as the surface model integrates: the film to a diameter, split at 40 h
      radial.film_range_m = kDiameter_m, radial.film_split_m = 40 * h;
      SeiSettings subdivided = radial;
      subdivided.easy_vertices = SeiSettings::Rule::subdivide;
      SeiResult a = integrate_surface(g, sei_test::table2_laws(), R, x, sei_test::R_b, radial);
      SeiResult b = integrate_surface(g, sei_test::table2_laws(), R, x, sei_test::R_b, subdivided);
      for (int law = 0; law < 3; ++law)
        worst_force = std::max(worst_force, (a.force[law] - b.force[law]).norm() / a.force[law].norm());
      worst_radius = std::max(worst_radius, std::abs(b.lubrication_radius_m / a.lubrication_radius_m - 1));
    }
    INFO("h = " << h << ": worst relative difference of a law's force " << worst_force
                  << ", of R_eff " << worst_radius);
    CHECK(worst_force < 1e-3);  // the integration itself is good to 1e-2 (sei.hpp)
    CHECK(worst_radius < 1e-4);
  }
}

TEST_CASE("a large hull's film lumped: the squeeze film within 3e-4 at the reuse's shifts",
          "[squeeze][search]") {
  // What the surface model does on hulls of 500 triangles or more (surface_forces.cpp): the
  // film of an integration lumped, then re-binned at gaps shifted by up to 2 % of the gap.
  std::mt19937 rng(29);
  const Shape s = load_mesh_shape(test::grain_path(8, 3.0), kDiameter_m);
  const SurfaceGeometry g = make_surface_geometry(s, sei_test::r_e);
  const double cutoff = sei_test::table2_laws().cutoff_m;
  double worst_radius = 0, worst_direction = 0;
  size_t nodes = 0, groups = 0;
  for (double h : {5e-9, 60e-9, 1e-6}) {
    for (int k = 0; k < 3; ++k) {
      Eigen::Quaterniond q = random_rotation(rng);
      Vector3d x = near_contact(s, q, random_unit(rng), h);
      const Eigen::Matrix3d R = q.toRotationMatrix();
      x += x.normalized() * (h - rounded_hull_gap(g, R, x, sei_test::R_b));
      SeiSettings st;
      st.film_range_m = kDiameter_m, st.film_split_m = 40 * h;
      SeiResult r = integrate_surface(g, sei_test::table2_laws(), R, x, sei_test::R_b, st);
      const Vector3d n = x.normalized();
      std::vector<FilmNode> near = lump_film_nodes(r.film, n, cutoff),
                            far = lump_film_nodes(r.film_far, n, cutoff);
      nodes += r.film.size() + r.film_far.size(), groups += near.size() + far.size();
      for (double shift : {-0.02, 0.0, 0.02}) {
        const double s_m = shift * r.h0_m;
        SqueezeFilmInput in{r.h0_m + s_m, r.h_film_m + s_m, cutoff};
        SqueezeFilm a = squeeze_film({{&r.film, s_m, n}, {&r.film_far, s_m, n}}, in);
        SqueezeFilm b = squeeze_film({{&near, s_m, n}, {&far, s_m, n}}, in);
        worst_radius = std::max(worst_radius, std::abs(b.radius_m / a.radius_m - 1));
        worst_direction = std::max(worst_direction, (b.centre_direction - a.centre_direction).norm());
      }
    }
  }
  INFO(nodes << " nodes in " << groups << " groups; worst relative R_eff difference "
             << worst_radius << ", of the pressure centre's direction " << worst_direction);
  CHECK(groups * 5 < nodes);  // worth it
  CHECK(worst_radius < 3e-4);  // 3e-5 measured
  CHECK(worst_direction < 2e-4);  // rad; 5e-5 measured: 27 nm at the bubble's surface
}
