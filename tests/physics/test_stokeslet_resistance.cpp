// The regularized Stokeslet solver (bubbledem/physics/stokeslet_resistance.hpp,
// docs/hydrodynamics.md section 7) against closed forms and published values: Stokes' sphere,
// the sphere beside a no-slip plane (Brenner 1961; Goldman, Cox & Brenner 1967; O'Neill 1964;
// Dean & O'Neill 1963; Jeffery 1915, as sphere_wall_resistance sums them), the cube's
// hydrodynamic radius (Hubbard & Douglas 1993), its convergence and Lorentz reciprocity.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/sphere_resistance.hpp"
#include "bubbledem/physics/stokeslet_resistance.hpp"
#include "bubbledem/shape.hpp"
#include "physics/hydro/stokeslet_kernels.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;
using Catch::Matchers::Contains;

namespace {
constexpr double kPi = std::numbers::pi, mu = 1e-3, d = 100e-6, a = d / 2;
const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

StokesletSettings coarse(int points) {
  StokesletSettings s;
  s.points = points;
  return s;
}

double rel(double x, double y) { return std::abs(x / y - 1); }

// The five sphere functions of a 6x6 matrix with n = +z (sphere_resistance.hpp's frame).
SphereResistance functions(const Matrix6d& m) {
  SphereResistance s;
  s.xa = m(2, 2) / (6 * kPi * mu * a);
  s.ya = m(0, 0) / (6 * kPi * mu * a);
  s.yb = -m(0, 4) / (4 * kPi * mu * a * a);
  s.xc = m(5, 5) / (8 * kPi * mu * a * a * a);
  s.yc = m(3, 3) / (8 * kPi * mu * a * a * a);
  return s;
}

Eigen::Vector3d above_wall(double gap) { return {0, 0, a + gap}; }
}  // namespace

TEST_CASE("the regularized image system has no velocity on the wall and is symmetric", "[hydro][stokeslet]") {
  const double eps = 0.1;
  for (const Eigen::Vector3d y : {Eigen::Vector3d(0.2, -0.1, 0.3), Eigen::Vector3d(-1, 0.5, 1.7)}) {
    for (const Eigen::Vector3d x : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.3, -0.4, 0)})
      CHECK(hydro::regularized_blakelet(x, y, eps).norm() < 1e-13);
    const Eigen::Vector3d x(0.4, 0.9, 0.6);
    const Eigen::Matrix3d k = hydro::regularized_blakelet(x, y, eps), kt = hydro::regularized_blakelet(y, x, eps);
    CHECK((k - kt.transpose()).norm() < 1e-13 * k.norm());
  }
  // Far from the wall (h -> infinity) the image terms vanish: the free-space regularized Stokeslet.
  const Eigen::Vector3d x(0, 0, 1e6 + 1), y(0.3, 0, 1e6);
  CHECK((hydro::regularized_blakelet(x, y, eps) - hydro::regularized_stokeslet(x, y, eps)).norm() < 1e-5);
}

TEST_CASE("the surface quadrature covers the surface: weights sum to its area, points on it, finer under the gap",
          "[hydro][stokeslet]") {
  SpacingRule rule;
  rule.background_m = 0.2 * a;
  const SurfaceQuadrature sphere = sphere_quadrature(Eigen::Vector3d::Zero(), a, rule);
  CHECK(sphere.area() == Approx(4 * kPi * a * a).epsilon(1e-12));
  for (const auto& x : sphere.points) CHECK(x.norm() == Approx(a).epsilon(1e-12));
  const Shape cube = resolve_shape("cube", d);
  const SurfaceQuadrature hull = hull_quadrature(cube.vertices_m, cube.triangles, rule);
  CHECK(hull.area() == Approx(cube.area_m2).epsilon(1e-12));
  const double half = 0.5 * std::cbrt(cube.volume_m3);
  for (const auto& x : hull.points) CHECK(x.cwiseAbs().maxCoeff() == Approx(half).epsilon(1e-9));
  // Beside a wall at gap 0.1 a the points under the gap are at most ~0.35 h x 1.5 apart.
  rule.wall_z = -1.1 * a;
  rule.grading = 0.35;
  const SurfaceQuadrature graded = sphere_quadrature(Eigen::Vector3d::Zero(), a, rule);
  CHECK(graded.points.size() > 2 * sphere.points.size());
  CHECK(graded.area() == Approx(4 * kPi * a * a).epsilon(1e-12));
  double nearest = INFINITY;  // the smallest weight sits under the gap
  for (double w : graded.weights) nearest = std::min(nearest, w);
  CHECK(std::sqrt(nearest) < 0.35 * 1.5 * 0.1 * a);
}

TEST_CASE("the Stokeslet sphere in free space has Stokes' 6 pi mu a and 8 pi mu a^3 within 1 %", "[hydro][stokeslet]") {
  const Shape sphere = make_sphere(d);
  for (double factor : {0.4, 0.5, 0.6}) {  // the regularisation's sensitivity
    StokesletSettings s = coarse(250);
    s.epsilon_factor = factor;
    const ParticleResistance r = particle_resistance(sphere, kIdentity, Eigen::Vector3d::Zero(), mu, s);
    const Matrix6d& m = r.matrix;
    const double coupling = m.topRightCorner<3, 3>().norm() / std::sqrt(m(0, 0) * m(3, 3));
    std::printf("sphere free space, eps/sqrt(w) %.1f, N %d (+%d): F %.5f T %.5f of Stokes', coupling %.1e\n",
                factor, r.fine.points, r.coarse->points, m(0, 0) / (6 * kPi * mu * a),
                m(3, 3) / (8 * kPi * mu * a * a * a), coupling);
    for (int i = 0; i < 3; ++i) {
      CHECK(m(i, i) == Approx(6 * kPi * mu * a).epsilon(0.01));
      CHECK(m(i + 3, i + 3) == Approx(8 * kPi * mu * a * a * a).epsilon(0.01));
    }
    CHECK(coupling < 0.01);  // none for a sphere; the bisected icosahedron is not quite symmetric
  }
}

TEST_CASE("the Stokeslet sphere converges to Stokes' drag at first order, and extrapolation gains a digit",
          "[hydro][stokeslet]") {
  const Shape sphere = make_sphere(d);
  std::vector<double> spacing, error;
  StokesletSettings s = coarse(12);
  s.extrapolate = false;
  for (int points : {12, 50, 200}) {
    s.points = points;
    const ParticleResistance r = particle_resistance(sphere, kIdentity, Eigen::Vector3d::Zero(), mu, s);
    spacing.push_back(std::sqrt(sphere.area_m2 / r.fine.points));
    error.push_back(rel(r.matrix(0, 0), 6 * kPi * mu * a));
    std::printf("sphere free space, N %d: drag error %.3g\n", r.fine.points, error.back());
  }
  for (int i = 1; i < 3; ++i) {
    CHECK(error[i] < error[i - 1]);
    const double order = std::log(error[i - 1] / error[i]) / std::log(spacing[i - 1] / spacing[i]);
    std::printf("observed order %.2f\n", order);
    CHECK(order > 0.7);
  }
  s.extrapolate = true;
  const ParticleResistance r = particle_resistance(sphere, kIdentity, Eigen::Vector3d::Zero(), mu, s);
  CHECK(rel(r.matrix(0, 0), 6 * kPi * mu * a) < 0.2 * error[2]);
}

// The five functions within 2 % (the coupling against the scale of its row and column,
// sqrt(ya yc) in the same units); xa, the lubrication-dominated squeeze, within xa_tolerance.
void check_wall(double eps, int points, double xa_tolerance) {
  const Shape sphere = make_sphere(d);
  const ParticleResistance r = particle_resistance(sphere, kIdentity, above_wall(eps * a), mu, coarse(points),
                                                   PlaneWall{0});
  const SphereResistance s = functions(r.matrix), exact = sphere_wall_resistance(eps);
  std::printf("sphere at h/a %.2f, N %d (+%d): xa %.4f/%.4f ya %.4f/%.4f yb %.4f/%.4f xc %.4f/%.4f yc %.4f/%.4f\n",
              eps, r.fine.points, r.coarse->points, s.xa, exact.xa, s.ya, exact.ya, s.yb, exact.yb, s.xc, exact.xc,
              s.yc, exact.yc);
  CHECK(rel(s.xa, exact.xa) < xa_tolerance);
  CHECK(rel(s.ya, exact.ya) < 0.02);
  CHECK(rel(s.xc, exact.xc) < 0.02);
  CHECK(rel(s.yc, exact.yc) < 0.02);
  CHECK(std::abs(s.yb - exact.yb) < 0.02 * 2 * std::sqrt(3 * exact.ya * exact.yc));
  CHECK((r.matrix - r.matrix.transpose()).norm() < 1e-10 * r.matrix.norm());
}

TEST_CASE("the Stokeslet sphere beside a no-slip plane is Brenner's within 3 % and Goldman, Cox & Brenner's within 2 %",
          "[hydro][stokeslet]") {
  // The squeeze xa, lubrication-dominated, is up to 3 % short at these settings
  // (docs/hydrodynamics.md section 7); the other four are within 2 %.
  for (double eps : {1.0, 0.3, 0.1}) check_wall(eps, 250, 0.03);
  check_wall(0.05, 120, 0.03);
}

TEST_CASE("the Stokeslet cube's hydrodynamic radius is Hubbard & Douglas's 0.662 of its side, isotropic",
          "[hydro][stokeslet]") {
  const Shape cube = resolve_shape("cube", d);
  const double side = std::cbrt(cube.volume_m3);
  for (const Eigen::Quaterniond& q : {kIdentity, Eigen::Quaterniond(0.8, 0.3, -0.4, 0.33).normalized()}) {
    const ParticleResistance r = particle_resistance(cube, q, Eigen::Vector3d::Zero(), mu, coarse(250));
    const Eigen::Vector3d k = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(r.matrix.topLeftCorner<3, 3>()).eigenvalues();
    const double radius = k.mean() / (6 * kPi * mu);
    std::printf("cube, N %d (+%d): R_h / side %.4f, shape factor %.4f, anisotropy %.2g, %.1f s\n", r.fine.points,
                r.coarse->points, radius / side, radius / a, (k.maxCoeff() - k.minCoeff()) / k.mean(),
                r.fine.seconds + r.coarse->seconds);
    // 2.5 %: the solver converges to 0.675 (docs/hydrodynamics.md section 7), 2 % above 0.662,
    // which is Hubbard & Douglas's estimate R_h ~ C (the electrostatic capacity), not a Stokes solution.
    CHECK(radius / side == Approx(0.662).epsilon(0.025));
    CHECK(radius / a == Approx(1.07).epsilon(0.025));  // against the sphere of equal volume
    CHECK(k.maxCoeff() - k.minCoeff() < 0.01 * k.mean());
    CHECK((r.matrix - r.matrix.transpose()).norm() < 1e-10 * r.matrix.norm());
  }
}

TEST_CASE("the Stokeslet resistance is reciprocal to round-off for a tilted cube beside the wall",
          "[hydro][stokeslet]") {
  const Shape cube = resolve_shape("cube", d);
  const Eigen::Quaterniond q = Eigen::Quaterniond(0.9, 0.2, 0.3, -0.1).normalized();
  double lowest = INFINITY;  // the hull's lowest vertex, about the centre
  for (const auto& v : cube.vertices_m) lowest = std::min(lowest, (q * v).z());
  const ParticleResistance r =
      particle_resistance(cube, q, Eigen::Vector3d(0, 0, 0.2 * a - lowest), mu, coarse(120), PlaneWall{0});
  CHECK((r.matrix - r.matrix.transpose()).norm() < 1e-10 * r.matrix.norm());
  CHECK(Eigen::SelfAdjointEigenSolver<Matrix6d>(r.matrix).eigenvalues().minCoeff() > 0);
}

TEST_CASE("the Stokeslet solver refuses an empty surface, a point below the wall and bad settings",
          "[hydro][stokeslet]") {
  const Shape sphere = make_sphere(d);
  CHECK_THROWS_WITH(stokeslet_resistance(SurfaceQuadrature{}, Eigen::Vector3d::Zero(), mu, 0.6),
                    Contains("at least one"));
  CHECK_THROWS_WITH(particle_resistance(sphere, kIdentity, Eigen::Vector3d(0, 0, 0.5 * a), mu, coarse(30), PlaneWall{0}),
                    Contains("not above the wall"));
  StokesletSettings s = coarse(30);
  s.epsilon_factor = 0;
  CHECK_THROWS_WITH(particle_resistance(sphere, kIdentity, Eigen::Vector3d::Zero(), mu, s),
                    Contains("regularisation factor"));
  s = coarse(5);
  CHECK_THROWS_WITH(particle_resistance(sphere, kIdentity, Eigen::Vector3d::Zero(), mu, s), Contains("at least 12"));
  s = coarse(100);
  s.max_points = 150;
  CHECK_THROWS_WITH(particle_resistance(sphere, kIdentity, above_wall(0.01 * a), mu, s, PlaneWall{0}),
                    Contains("max_points = 150"));
}
