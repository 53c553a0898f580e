// Each force law against values computed by hand (docs/model.md section 3). The expected numbers
// were evaluated independently (Python, double precision) for the paper's system:
// R = 50 um, R_b = 500 um, R* = 45.4545 um, theta = 55.4 deg chemistry of Table 2.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "physics/forces.hpp"

using namespace bubbledem::forces;
using Catch::Detail::Approx;

namespace {
constexpr double R = 50e-6, R_b = 500e-6, R_star = R * R_b / (R + R_b);
constexpr double A = 8.75e-21, K = 2.62e-19, psi_p = -25.2e-3, psi_b = -45e-3;
constexpr double kappa = 1 / 96e-9, eps_r = 78.5, mu = 1e-3, sigma = 0.072;
constexpr double deg = std::numbers::pi / 180;
}  // namespace

TEST_CASE("gravity and buoyancy: (4/3) pi R^3 rho g and the cap-corrected displaced volume",
          "[forces]") {
  CHECK(gravity_z_N(R, 3300, 9.8) == Approx(-1.6933184402848988e-08).epsilon(1e-12));
  CHECK(buoyancy_z_N(R, 1000, 9.8, 0) == Approx(5.131268000863329e-09).epsilon(1e-12));
  CHECK(buoyancy_z_N(R, 1000, 9.8, 0.3) == Approx(5.1237052923792376e-09).epsilon(1e-12));
  CHECK(buoyancy_z_N(R, 1000, 9.8, 0.9) == Approx(4.649750407034696e-09).epsilon(1e-12));
  // A particle fully inside the bubble (alpha = pi) displaces no water.
  CHECK(std::abs(buoyancy_z_N(R, 1000, 9.8, std::numbers::pi)) < 1e-22);
}

TEST_CASE("Stokes drag coefficients 6 pi mu R and 8 pi mu R^3", "[forces]") {
  CHECK(stokes_drag_coefficient_N_s_m(mu, R) == Approx(9.42477796076938e-07).epsilon(1e-12));
  CHECK(rotational_drag_coefficient_N_m_s(mu, R) == Approx(3.141592653589793e-15).epsilon(1e-12));
}

TEST_CASE("Taylor lubrication 6 pi mu R*^2 (1/h - 1/h_L), zero beyond h_L", "[forces]") {
  double h_L = 100e-6;
  CHECK(lubrication_coefficient_N_s_m(mu, R_star, 1e-9, 1e-9, h_L) ==
        Approx(0.038944974020618896).epsilon(1e-10));
  CHECK(lubrication_coefficient_N_s_m(mu, R_star, 1e-7, 1e-7, h_L) ==
        Approx(0.0003890641811077939).epsilon(1e-10));
  CHECK(lubrication_coefficient_N_s_m(mu, R_star, 1e-5, 1e-5, h_L) ==
        Approx(3.5050827126828272e-06).epsilon(1e-10));
  CHECK(lubrication_coefficient_N_s_m(mu, R_star, h_L, h_L, h_L) == 0);
  CHECK(lubrication_coefficient_N_s_m(mu, R_star, 2 * h_L, 2 * h_L, h_L) == 0);
}

TEST_CASE("van der Waals and hydrophobic: -C R* / (6 h^2), attractive", "[forces]") {
  struct Row {
    double h, vdw, hyd;
  };
  for (Row r : {Row{0.5e-9, -2.6515151515e-07, -7.9393939394e-06},
                Row{1e-9, -6.6287878788e-08, -1.9848484848e-06},
                Row{10e-9, -6.6287878788e-10, -1.9848484848e-08},
                Row{61.5e-9, -1.7526043701e-11, -5.2477982282e-10},
                Row{1e-6, -6.6287878788e-14, -1.9848484848e-12}}) {
    CHECK(van_der_waals_N(A, R_star, r.h) == Approx(r.vdw).epsilon(1e-9));
    CHECK(hydrophobic_N(K, R_star, r.h) == Approx(r.hyd).epsilon(1e-9));
  }
}

TEST_CASE("double layer is -dV/dh of the constant-potential HHF energy", "[forces]") {
  // The like-signed values were also checked against a central difference of
  // V = pi eps0 eps_r R* [2 psi_p psi_b ln((1+e^-kh)/(1-e^-kh)) + (psi_p^2+psi_b^2) ln(1-e^-2kh)].
  struct Row {
    double h, like, unlike;
  };
  for (Row r : {Row{0.5e-9, -7.5077667857e-08, -9.7548172725e-07},
                Row{1e-9, -3.6173983512e-08, -4.8636990702e-07},
                Row{10e-9, -1.2769976517e-09, -4.6216090000e-08},
                Row{61.5e-9, 1.3067681798e-09, -5.5358865604e-09},
                Row{100e-9, 1.1078969520e-09, -2.6724278681e-09},
                Row{1e-6, 1.4035312315e-13, -1.4036297712e-13}}) {
    CHECK(double_layer_N(eps_r, R_star, kappa, psi_p, psi_b, r.h) == Approx(r.like).epsilon(1e-8));
    CHECK(double_layer_N(eps_r, R_star, kappa, -psi_p, psi_b, r.h) ==
          Approx(r.unlike).epsilon(1e-8));
  }
  SECTION("like-signed potentials repel at large gaps, unlike ones attract") {
    CHECK(double_layer_N(eps_r, R_star, kappa, psi_p, psi_b, 200e-9) > 0);
    CHECK(double_layer_N(eps_r, R_star, kappa, -psi_p, psi_b, 200e-9) < 0);
  }
  SECTION("far out, where the exponentials underflow: the formula's own value, -0") {
    for (double kh : {700.0, 745.0, 746.0, 746.5, 800.0, 5000.0, 1e6}) {
      const double h = kh / kappa;
      const double e1 = std::exp(-kappa * h), e2 = e1 * e1, denom = -std::expm1(-2 * kappa * h);
      const double formula = -std::numbers::pi * kVacuumPermittivity_F_m * eps_r * R_star *
                             (2 * psi_p * psi_b * (-2 * kappa * e1 / denom) +
                              (psi_p * psi_p + psi_b * psi_b) * (2 * kappa * e2 / denom));
      const double got = double_layer_N(eps_r, R_star, kappa, psi_p, psi_b, h);
      CHECK(got == Approx(formula).epsilon(1e-12).margin(0));
      CHECK(std::signbit(got) == std::signbit(formula));
      if (kh >= 746) CHECK((got == 0 && std::signbit(got)));
    }
  }
}

TEST_CASE("contact spring k delta only while overlapping", "[forces]") {
  CHECK(contact_spring_N(1.0, -2e-6) == Approx(2e-6));
  CHECK(contact_spring_N(1.0, 2e-6) == 0);
}

TEST_CASE("capillary -2 pi R sigma sin a sin(theta - a) and pressure force", "[forces]") {
  double theta = 55.4 * deg;
  CHECK(capillary_N(R, sigma, 0.2, theta) == Approx(-3.118312715627653e-06).epsilon(1e-10));
  CHECK(capillary_N(R, sigma, 0.6, theta) == Approx(-4.581732618349775e-06).epsilon(1e-10));
  CHECK(capillary_N(R, sigma, 1.2, theta) == Approx(4.869630217750891e-06).epsilon(1e-10));
  CHECK(capillary_N(R, sigma, 0, theta) == 0);
  // The pressure force with H = 1 mm: pi R^2 sin^2 a (2 sigma / R_b - rho g H).
  CHECK(pressure_N(R, sigma, R_b, 1000, 9.8, 1e-3, 0.2) ==
        Approx(8.62399835098009e-08).epsilon(1e-10));
  CHECK(pressure_N(R, sigma, R_b, 1000, 9.8, 1e-3, 1.2) ==
        Approx(1.8980832540985486e-06).epsilon(1e-10));
}

TEST_CASE("capillary stiffness is -dF/dh, 2 pi sigma at alpha = theta", "[forces]") {
  double theta = 55.4 * deg;
  CHECK(capillary_stiffness_N_m(sigma, theta, theta) == Approx(2 * std::numbers::pi * sigma).epsilon(1e-12));
  // Against a central difference in h (delta' = h_crit - h, cos a = 1 - delta'/R).
  for (double dp : {5e-6, 15e-6, 25e-6}) {
    double e = 1e-10;
    auto F = [&](double delta) { return capillary_N(R, sigma, central_angle_rad(delta, R), theta); };
    double dF_dh = -(F(dp + e) - F(dp - e)) / (2 * e);  // dh = -d delta'
    CHECK(capillary_stiffness_N_m(sigma, central_angle_rad(dp, R), theta) ==
          Approx(-dF_dh).epsilon(1e-5));
  }
}

TEST_CASE("central angle from penetration: cos a = 1 - delta'/R", "[forces]") {
  CHECK(central_angle_rad(0, R) == 0);
  CHECK(central_angle_rad(-1e-9, R) == 0);
  CHECK(central_angle_rad(R, R) == Approx(std::numbers::pi / 2));
  CHECK(central_angle_rad(R * (1 - std::cos(0.7)), R) == Approx(0.7).epsilon(1e-12));
  CHECK(central_angle_rad(3 * R, R) == Approx(std::numbers::pi));
}
