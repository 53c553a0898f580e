// The surface model's reuse of an integration (SeiCache, surface_forces.hpp): it depends on
// the pose relative to the bubble only, a reuse at a nearby gap and pose reproduces a fresh
// integration (the squeeze film summed again at the actual gap), and a move beyond the rule
// integrates afresh.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>

#include "bubbledem/config.hpp"
#include "physics/surface_forces.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;

namespace {
struct Setup {
  Params p;
  Derived d;
  Shape shape = resolve_shape("irregular-e", 100e-6);
  SurfaceGeometry geometry;
  Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Setup() {
    resolve_chemistry(p);  // Table 2 at the default theta
    d = derive(p, shape.equivalent_radius_m);
    geometry = make_surface_geometry(shape, p.edge_radius_m);
  }
  // The film forces with the centre at polar angle `polar` (rad) about y, the particle
  // turned with its orbit by `follow` times that angle, its lowest vertex (rounded) h above
  // the bubble's height there; the gap passed is the rounded hull's exact one (the
  // simulation's certified gap), returned in `gap_m`.
  SurfaceFilmForces at(double h, double polar, double follow, SeiCache* cache,
                       double* gap_m = nullptr) const {
    Eigen::Matrix3d orbit = Eigen::AngleAxisd(polar, Eigen::Vector3d::UnitY()).toRotationMatrix();
    SurfaceFilm film{&geometry, Eigen::AngleAxisd(follow * polar, Eigen::Vector3d::UnitY()) * rotation};
    // The closest point: the lowest support point along the direction to the bubble centre.
    Eigen::Vector3d down = orbit * Eigen::Vector3d(0, 0, -1);
    double support = 0;
    for (const auto& v : shape.vertices_m) support = std::max(support, (film.rotation * v).dot(down));
    Eigen::Vector3d x = -down * (p.bubble_radius_m + h + p.edge_radius_m + support);
    double exact = rounded_hull_gap(geometry, film.rotation, x, p.bubble_radius_m);
    if (gap_m) *gap_m = exact;
    Gap gap{exact, x + down * (support + p.edge_radius_m), -down};
    return surface_film_forces(p, d, film, cache, x, gap);
  }
};
}  // namespace

TEST_CASE("the SEI reuse: within the rule it reproduces a fresh integration at the actual gap",
          "[surface]") {
  Setup s;
  for (double h : {3e-6, 100e-9}) {
    CAPTURE(h);
    SeiCache cache;
    cache.extent_m = s.shape.circumscribed_radius_m + s.p.edge_radius_m;
    const double f = cache.gap_fraction;
    double g1 = 0, g2 = 0;
    SurfaceFilmForces first = s.at(h, 0, 0, &cache, &g1);
    REQUIRE(cache.integrated == 1);
    // The same pose relative to the bubble (carried 0.1 rad round its orbit, turning with it),
    // 0.9 f h closer: reused; R_eff summed again at the new gap, the van der Waals force
    // carried by (h / h')^2; both as a fresh integration there.
    const double h2 = h - 0.9 * f * g1;
    SurfaceFilmForces same = s.at(h2, 0.1, 1, &cache, &g2);
    CHECK(cache.reused == 1);
    SurfaceFilmForces fresh = s.at(h2, 0.1, 1, nullptr);
    CHECK(same.lubrication_radius_m == Approx(fresh.lubrication_radius_m).epsilon(0.005));
    CHECK(same.lubrication_radius_m != first.lubrication_radius_m);  // not frozen
    CHECK((same.force[0] - fresh.force[0]).norm() < 0.01 * fresh.force[0].norm());
    CHECK((same.pressure_direction - fresh.pressure_direction).norm() < 1e-3);
    CHECK(same.force[0].norm() == Approx(first.force[0].norm() * (g1 / g2) * (g1 / g2)));
    // Turned relative to the bubble by half the allowed angle: reused, as a fresh one.
    double lever = std::min(cache.extent_m, 2 * std::sqrt(cache.extent_m * g1));
    double allowed = f * g1 / lever;
    SurfaceFilmForces turned = s.at(h, 0.1, 1 + 0.5 * allowed / 0.1, &cache);
    CHECK(cache.reused == 2);
    SurfaceFilmForces turned_fresh = s.at(h, 0.1, 1 + 0.5 * allowed / 0.1, nullptr);
    CHECK(turned.lubrication_radius_m == Approx(turned_fresh.lubrication_radius_m).epsilon(0.005));
    CHECK(cache.far_integrated == 1);  // the far film held throughout
    CHECK((turned.force[0] - turned_fresh.force[0]).norm() < 0.01 * turned_fresh.force[0].norm());
    // Turned by twice the allowed angle, or the gap moved by more than f: integrated afresh.
    s.at(h, 0.1, 1 + 2 * allowed / 0.1, &cache);
    CHECK(cache.integrated == 2);
    s.at(h - 1.5 * f * g1, 0.1, 1 + 2 * allowed / 0.1, &cache);
    CHECK(cache.integrated == 3);
    // f = 0: every call integrates.
    cache.gap_fraction = 0;
    s.at(h - 1.5 * f * g1, 0.1, 1 + 2 * allowed / 0.1, &cache);
    CHECK(cache.integrated == 4);
  }
}
