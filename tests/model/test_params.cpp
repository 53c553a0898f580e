// Derived quantities and the Table 2 chemistry (docs/model.md sections 1, 3, 4).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/params.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;

TEST_CASE("Schulze's h_crit gives 53.8, 61.5 and 69.5 nm", "[params]") {
  const double deg = std::numbers::pi / 180;
  CHECK(schulze_critical_thickness_m(35.6 * deg) * 1e9 == Approx(53.8038).epsilon(1e-5));
  CHECK(schulze_critical_thickness_m(55.4 * deg) * 1e9 == Approx(61.5260).epsilon(1e-5));
  CHECK(schulze_critical_thickness_m(85.7 * deg) * 1e9 == Approx(69.4929).epsilon(1e-5));
}

TEST_CASE("derived: R*, mass, h_L and the dashpot eta = -2 ln(e) sqrt(mk)/sqrt(pi^2+ln^2 e)",
          "[params]") {
  Params p;
  resolve_chemistry(p);
  Derived d = derive(p, 50e-6);
  CHECK(d.R_star == Approx(4.545454545454546e-05).epsilon(1e-12));
  CHECK(d.mass_kg == Approx(1.7278759594743863e-09).epsilon(1e-12));
  CHECK(d.h_L == Approx(100e-6));
  CHECK(d.eta_N_s_m == Approx(3.790559486532946e-05).epsilon(1e-10));
  CHECK(d.A_J == 8.75e-21);
  CHECK(d.K_J == 2.62e-19);
  CHECK(d.psi_p_V == Approx(-25.2e-3));
}

TEST_CASE("chemistry outside Table 2 must be given", "[params]") {
  Params p;
  p.contact_angle_rad = 70 * std::numbers::pi / 180;
  CHECK_THROWS_AS(resolve_chemistry(p), InputError);
  p.particle_potential_V = -0.03;
  p.hamaker_J = 1e-21;
  p.hydrophobic_constant_J = 0;
  CHECK_NOTHROW(resolve_chemistry(p));
}
