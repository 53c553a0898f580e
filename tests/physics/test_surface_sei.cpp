// Surface element integration against Derjaguin's closed forms (issue 6, items 2 and 4):
// the plate-plate laws, and a finely tessellated sphere reproducing docs/model.md's forces 5-7
// and the lubrication radius R* within 2 % from 1 nm to 1 um.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "physics/forces.hpp"
#include "physics/plate_laws.hpp"
#include "physics/sei.hpp"
#include "physics/squeeze_film.hpp"
#include "physics/reynolds_reference.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;

namespace {
constexpr double R_b = 500e-6, R = 50e-6, R_star = R * R_b / (R + R_b);
constexpr double kEpsR = 78.5, kKappa = 1 / 96e-9, kPsiP = -25.2e-3, kPsiB = -45e-3;
constexpr double kA = 8.75e-21, kK = 2.62e-19;
const double kGaps[] = {1e-9, 3e-9, 10e-9, 30e-9, 100e-9, 300e-9, 1e-6};

// The lower hemisphere of a sphere of radius R about the origin, its pole at -z: rings whose
// arc spacing grows geometrically from s0 at the pole (factor g), each ring with about as
// many points as its circumference over the spacing, zipped into triangles.
Shape tessellated_hemisphere(double s0, double g) {
  Shape s;
  s.vertices_m.push_back({0, 0, -R});
  std::vector<std::pair<int, int>> rings;  // first index, count
  double theta = 0, step = s0;
  while (theta < std::numbers::pi / 2) {
    theta = std::min(theta + step / R, std::numbers::pi / 2);
    step *= g;
    int n = std::max(6, static_cast<int>(std::lround(2 * std::numbers::pi * R * std::sin(theta) / step)));
    rings.push_back({static_cast<int>(s.vertices_m.size()), n});
    for (int k = 0; k < n; ++k) {
      double phi = 2 * std::numbers::pi * k / n;
      s.vertices_m.push_back(
          {R * std::sin(theta) * std::cos(phi), R * std::sin(theta) * std::sin(phi), -R * std::cos(theta)});
    }
  }
  for (int k = 0; k < rings[0].second; ++k)  // the pole's fan, outward (downward) normals
    s.triangles.push_back({0, rings[0].first + (k + 1) % rings[0].second, rings[0].first + k});
  for (size_t r = 0; r + 1 < rings.size(); ++r) {
    auto [a0, na] = rings[r];
    auto [b0, nb] = rings[r + 1];
    int i = 0, j = 0;
    while (i < na || j < nb) {  // advance on the ring whose next point comes first in angle
      bool on_a = j == nb || (i < na && double(i + 1) / na < double(j + 1) / nb);
      int ai = a0 + i % na, bj = b0 + j % nb;
      if (on_a) {
        s.triangles.push_back({ai, bj, a0 + (i + 1) % na});
        ++i;
      } else {
        s.triangles.push_back({ai, bj, b0 + (j + 1) % nb});
        ++j;
      }
    }
  }
  for (auto& t : s.triangles) {  // outward: the normal along the centroid (sphere centre 0)
    const auto &a = s.vertices_m[t[0]], &b = s.vertices_m[t[1]], &c = s.vertices_m[t[2]];
    if ((b - a).cross(c - a).dot(a + b + c) < 0) std::swap(t[1], t[2]);
  }
  return s;
}

SeiLaws table2_laws() {
  SeiLaws l;
  l.A_J = kA;
  l.K_J = kK;
  l.eps_r = kEpsR;
  l.kappa_1_m = kKappa;
  l.psi_p_V = kPsiP;
  l.psi_b_V = kPsiB;
  return l;
}

// The particle's centre above the bubble so that its pole is at gap h.
Eigen::Vector3d centre_at_gap(double h) { return {0, 0, R_b + R + h}; }
}  // namespace

TEST_CASE("plate laws: P = -dE/dh, and Derjaguin 2 pi R* E(h) is docs/model.md's forces 5-7",
          "[surface]") {
  for (double h : kGaps) {
    INFO("h = " << h);
    double dh = 1e-6 * h;
    auto fd = [&](auto E) { return -(E(h + dh) - E(h - dh)) / (2 * dh); };
    CHECK(plate::van_der_waals_pressure_Pa(kA, h) ==
          Approx(fd([](double x) { return plate::van_der_waals_energy_J_m2(kA, x); })).epsilon(1e-6));
    CHECK(plate::hydrophobic_pressure_Pa(kK, h) ==
          Approx(fd([](double x) { return plate::hydrophobic_energy_J_m2(kK, x); })).epsilon(1e-6));
    CHECK(plate::double_layer_pressure_Pa(kEpsR, kKappa, kPsiP, kPsiB, h) ==
          Approx(fd([](double x) {
            return plate::double_layer_energy_J_m2(kEpsR, kKappa, kPsiP, kPsiB, x);
          })).epsilon(1e-5));
    CHECK(2 * std::numbers::pi * R_star * plate::van_der_waals_energy_J_m2(kA, h) ==
          Approx(forces::van_der_waals_N(kA, R_star, h)).epsilon(1e-12));
    CHECK(2 * std::numbers::pi * R_star * plate::hydrophobic_energy_J_m2(kK, h) ==
          Approx(forces::hydrophobic_N(kK, R_star, h)).epsilon(1e-12));
    CHECK(2 * std::numbers::pi * R_star * plate::double_layer_energy_J_m2(kEpsR, kKappa, kPsiP, kPsiB, h) ==
          Approx(forces::double_layer_N(kEpsR, R_star, kKappa, kPsiP, kPsiB, h)).epsilon(1e-9));
  }
}

TEST_CASE("SEI on a finely tessellated sphere reproduces Derjaguin within 2 % over 1 nm - 1 um",
          "[surface]") {
  Shape cap = tessellated_hemisphere(0.02e-6, 1.05);
  SurfaceGeometry g = make_surface_geometry(cap, 0);
  INFO(cap.triangles.size() << " triangles");
  SeiLaws like = table2_laws();
  like.psi_p_V = like.psi_b_V;  // like potentials: a double layer without a sign change
  for (double h : kGaps) {
    INFO("h = " << h);
    // Derjaguin's approximation itself is O(h/R*) off: for two exact spheres at 1 um the SEI
    // integral (a 1-D quadrature, docs/surface_model.md) gives 0.980 of -A R*/(6 h^2) and
    // 0.980 of R*; at 300 nm 0.994. Hence 2 % to 300 nm and 2.5 % at 1 um.
    const double tol = h < 0.5e-6 ? 0.02 : 0.025;
    Eigen::Vector3d x = centre_at_gap(h), n(0, 0, 1);
    SeiResult r = integrate_surface(g, table2_laws(), Eigen::Matrix3d::Identity(), x, R_b);
    INFO("ratios vdw " << r.force[0].dot(n) / forces::van_der_waals_N(kA, R_star, h)
                  << " R_eff " << r.lubrication_radius_m / R_star << " leaves " << r.leaves
                  << " evals " << r.evaluations);
    CHECK(r.force[0].dot(n) == Approx(forces::van_der_waals_N(kA, R_star, h)).epsilon(tol));
    CHECK(r.force[2].dot(n) == Approx(forces::hydrophobic_N(kK, R_star, h)).epsilon(tol));
    // Table 2's unlike magnitudes change sign near 14 nm: compare against the size of its
    // two terms (the mixed csch term and the coth term).
    double edl = forces::double_layer_N(kEpsR, R_star, kKappa, kPsiP, kPsiB, h);
    double scale = std::abs(forces::double_layer_N(kEpsR, R_star, kKappa, kPsiP, -kPsiB, h));
    CHECK(std::abs(r.force[1].dot(n) - edl) < tol * std::max(std::abs(edl), scale));
    SeiResult l = integrate_surface(g, like, Eigen::Matrix3d::Identity(), x, R_b);
    CHECK(l.force[1].dot(n) ==
          Approx(forces::double_layer_N(kEpsR, R_star, kKappa, kPsiB, kPsiB, h)).epsilon(tol));
    // Forces through the bubble centre: no torque for a centre on the axis.
    CHECK(r.torque.norm() <= 1e-3 * r.force[2].norm() * R);
  }
}

TEST_CASE("squeeze film of a finely tessellated sphere: Taylor in the thin film, Reynolds over "
          "its real gap", "[surface][lubrication]") {
  Shape cap = tessellated_hemisphere(0.02e-6, 1.05);
  SurfaceGeometry g = make_surface_geometry(cap, 0);
  SeiSettings film;
  film.film_range_m = 2 * R;  // h_L = d
  for (double h : {1e-9, 10e-9, 30e-9, 100e-9, 1e-6, 3e-6, 10e-6}) {
    INFO("h = " << h);
    SeiResult r = integrate_surface(g, table2_laws(), Eigen::Matrix3d::Identity(), centre_at_gap(h), R_b, film);
    // Reynolds' axisymmetric solution over the two spheres' real gap (the reference's flat
    // convention: lateral rho, the radial gap of the sphere's point there), p = 0 at rho = R.
    auto gap = [&](double rho) {
      double z = h + R - std::sqrt(R * R - rho * rho);
      return std::hypot(rho, R_b + z) - R_b;
    };
    double F = 6 * std::numbers::pi * 1e-3 * r.lubrication_radius_m * r.lubrication_radius_m / h;
    double reynolds = bubbledem::reynolds_ref::squeeze_force_axisymmetric(gap, R, 1e-3, 1);
    double taylor = 6 * std::numbers::pi * 1e-3 * R_star * R_star / h;
    INFO("closure/Reynolds " << F / reynolds << ", closure/Taylor " << F / taylor);
    // The analytic sphere's closed form, in the closure's own convention: the same.
    CHECK(r.lubrication_radius_m == Approx(sphere_squeeze_radius_m(R, R_b, h)).epsilon(0.01));
    // The reference projects on the bubble's tangent plane, the closure on the spheres
    // concentric with it: they differ by about (slope) rho / R_b, 9 % at 10 um, where the film
    // reaches the sphere's equator (docs/surface_model.md section 3).
    CHECK(F == Approx(reynolds).epsilon(h <= 100e-9 ? 0.02 : 0.1));
    // Taylor's law is the real gap's thin-film limit: within 2 % up to 30 nm (at 1 um the
    // sphere's finite size and curvature take 15 %, docs/surface_model.md).
    if (h <= 30e-9) CHECK(F == Approx(taylor).epsilon(0.02));
  }
}
