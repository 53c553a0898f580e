// The squeeze-film reference (physics/reynolds_reference.hpp) against its closed forms.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "physics/reynolds_reference.hpp"

using namespace bubbledem::reynolds_ref;

namespace {
constexpr double mu = 1e-3, v = 1e-6;
}

TEST_CASE("reynolds_ref: square-plate constant from its double series", "[lubrication]") {
  double s = 0;  // (64/pi^6) sum_{m,n odd} 1/(m^2 n^2 (m^2+n^2)), truncated at 999
  for (int m = 1; m < 1000; m += 2)
    for (int n = 1; n < 1000; n += 2) s += 1.0 / (double(m) * m * n * n * (double(m) * m + double(n) * n));
  CHECK(64 / std::pow(std::numbers::pi, 6) * s == Approx(square_plate_constant()).epsilon(1e-9));
  CHECK(square_plate_constant() == Approx(0.0351442).epsilon(2e-6));
}

TEST_CASE("reynolds_ref: rectangle FV reproduces Stefan's square plate", "[lubrication]") {
  const double h = 1e-7, half = 50e-6;
  const double F = squeeze_force_rectangle([h](double, double) { return h; }, half, half, mu, v, 40);
  CHECK(F == Approx(stefan_square_plate_force(2 * half, h, mu, v)).epsilon(5e-3));  // 0.24 %
}

TEST_CASE("reynolds_ref: axisymmetric quadrature against closed forms", "[lubrication]") {
  for (double h0 : {1e-9, 1e-6, 1e-4}) {
    const double R = 500e-6, w = std::sqrt(2 * R * h0);
    const auto gap = [=](double r) { return h0 + r * r / (2 * R); };
    CHECK(squeeze_force_axisymmetric(gap, 1e3 * w, mu, v) ==
          Approx(paraboloid_disc_force(h0, R, 1e3 * w, mu, v)).epsilon(1e-9));
    CHECK(squeeze_force_axisymmetric(gap, 1e6 * w, mu, v) ==
          Approx(6 * std::numbers::pi * mu * v * R * R / h0).epsilon(1e-9));
    CHECK(squeeze_force_axisymmetric([=](double) { return h0; }, 1e-3, mu, v) ==
          Approx(stefan_disc_force(1e-3, h0, mu, v)).epsilon(1e-12));
  }
}

TEST_CASE("reynolds_ref: square plate facing a sphere lies between its in- and circumscribed discs", "[lubrication]") {
  const double Rb = 500e-6, h0 = 1e-8, L = 20 * std::sqrt(2 * Rb * h0);
  const auto gap = [=](double x, double y) { return h0 + (x * x + y * y) / (2 * Rb); };
  const double F = squeeze_force_rectangle(gap, L, L, mu, v, 100, 2.0);
  CHECK(F > paraboloid_disc_force(h0, Rb, L, mu, v));
  CHECK(F < paraboloid_disc_force(h0, Rb, std::sqrt(2.0) * L, mu, v));
}

TEST_CASE("reynolds_ref: elliptic paraboloid closed form against the rectangle FV", "[lubrication]") {
  const double Rx = 2e-6, Ry = 5e-4, h0 = 1e-8;
  const double X = 20 * std::sqrt(2 * Rx * h0), Y = 20 * std::sqrt(2 * Ry * h0);
  const auto gap = [=](double x, double y) { return h0 + x * x / (2 * Rx) + y * y / (2 * Ry); };
  const double F = squeeze_force_rectangle(gap, X, Y, mu, v, 100, 3.0);
  CHECK(F == Approx(squeeze_force_elliptic_paraboloid(h0, Rx, Ry, mu, v)).epsilon(0.02));  // -0.38 %
}

TEST_CASE("reynolds_ref: cylinder on a plane against a long rectangle", "[lubrication]") {
  const double r = 1e-5, h0 = 1e-8, X = 20 * std::sqrt(2 * r * h0), Y = 10 * X;
  const auto gap = [=](double x, double) { return h0 + x * x / (2 * r); };
  // Lengthening the strip by 2Y adds 2Y of the end-free middle: (F2 - F1) / (2Y) = F / L.
  const double F1 = squeeze_force_rectangle(gap, X, Y, mu, v, RectangleGrid{200, 20, 2.0, 0.0});
  const double F2 = squeeze_force_rectangle(gap, X, 2 * Y, mu, v, RectangleGrid{200, 40, 2.0, 0.0});
  CHECK((F2 - F1) / (2 * Y) ==
        Approx(cylinder_on_plane_force_per_length_truncated(h0, r, X, mu, v)).epsilon(1e-3));
  CHECK(cylinder_on_plane_force_per_length_truncated(h0, r, X, mu, v) ==
        Approx(cylinder_on_plane_force_per_length(h0, r, mu, v)).epsilon(1e-3));
}
