// The efficiency search against closed forms (docs/flow.md, "Validation"): interception only,
// E_c = f(1 + R_p/R_b); settling, E_c = [U f(1 + a) + w_s (1 + a)^2] / (U + w_s), whose point
// limit is w_s / (U + w_s); and E_c independent of the release height.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "bubbledem/physics/flow_fields.hpp"
#include "bubbledem/run/efficiency.hpp"
#include "bubbledem/shape.hpp"

using namespace bubbledem;

namespace {

// A sphere of radius a R_b in a 1 mm bubble's flow, with the film forces (lubrication and the
// surface forces) off and a 1 nm collision gap, so that only the flow, the drag and the body
// forces decide whether it reaches the bubble; numerics coarsened along the path (the approach
// itself is still limited by the gap: numerics.gap_fraction).
Params bare_particle(FlowModel flow, double a, double U_m_s) {
  Params p;
  p.flow_model = flow;
  p.rise_velocity_m_s = U_m_s;
  p.particle_diameter_m = 2 * a * p.bubble_radius_m;
  for (Force f : {Force::lubrication, Force::van_der_waals, Force::double_layer, Force::hydrophobic})
    p.forces_on[static_cast<int>(f)] = false;
  p.critical_thickness_m = 1e-9;
  p.path_fraction = 0.05;
  p.efficiency_samples = 1;
  p.efficiency_tolerance = 1e-3;
  return p;
}

EfficiencyResult efficiency(const Params& p) {
  return find_efficiency(compile(p, resolve_shape("sphere", p.particle_diameter_m)));
}

double f_of(FlowModel flow, double r) {
  Params p;
  p.flow_model = flow;
  return dynamic_cast<const AnalyticFlow&>(*make_flow(p)).f(r);
}

}  // namespace

TEST_CASE("efficiency: a neutrally buoyant particle follows its streamline, E_c = f(1 + R_p/R_b) "
          "within 1 % in the stokes, hadamard and potential flows at U = 1, 10, 100, 300 mm/s",
          "[flow][efficiency][flow_inertia]") {
  // rho_p = rho_l, no gravity: with the liquid's acceleration m_f Du/Dt and the added mass
  // C_A m_f (Du/Dt - dv/dt), v = u(x) solves the particle's equation exactly (docs/flow.md),
  // so E_c is the interception closed form at any Stokes number tau U / R_b, tau =
  // 2 rho R^2 / 9 mu: a = 0.04 (R_p = 20 um, R_b = 0.5 mm) gives St = 1.8e-4, 1.8e-3, 0.018
  // and 0.053. Steps up to 5 us m/s / U, 0.2 m / U of time allowed (the axis's approach to the
  // stokes flow's stagnation point is slow). Collision at a 10 nm gap (at 1 nm the approach at
  // ~3aU = 36 mm/s would need steps below numerics.min_dt_s): the centre's streamline reaches
  // r = 1 + a + h_c / R_b.
  const double a = 0.04, h_c = 10e-9;
  for (double U : {0.001, 0.01, 0.1, 0.3})
    for (FlowModel flow : {FlowModel::stokes, FlowModel::hadamard, FlowModel::potential}) {
      Params p = bare_particle(flow, a, U);
      p.critical_thickness_m = h_c;
      p.max_dt_s = 5e-6 / U;
      p.max_time_s = 0.2 / U;
      p.particle_density_kg_m3 = p.liquid_density_kg_m3;
      p.gravity_m_s2 = 0;
      EfficiencyResult e = efficiency(p);
      const double expected = f_of(flow, 1 + a + h_c / p.bubble_radius_m);
      const double R = a * p.bubble_radius_m;
      const double St = 2 * p.particle_density_kg_m3 * R * R * U / (9 * p.viscosity_Pa_s * p.bubble_radius_m);
      INFO("flow " << static_cast<int>(flow) << ", U " << U << " m/s, St " << St << ": E_c "
                   << e.collision_efficiency << ", f(1 + a) " << expected << ", error "
                   << (e.collision_efficiency / expected - 1) * 100 << " %, x_g "
                   << e.grazing_offset_m * 1e6 << " um, " << e.trajectories << " trajectories");
      CHECK(e.settling_speed_m_s == 0);
      CHECK(e.collision_efficiency == Approx(expected).epsilon(0.01));
      CHECK(e.attachment_efficiency == 1);  // colliding within h_crit ruptures the film
    }
}

TEST_CASE("efficiency: without the liquid's inertia a neutrally buoyant particle drifts off its "
          "streamline in potential flow at U = 300 mm/s", "[flow][efficiency][flow_inertia]") {
  // The forces switched off: the particle lags the decelerating liquid ahead of the bubble and
  // is carried round it (the drift the Maxey-Riley forces remove): E_c falls well below f(1 + a).
  const double a = 0.04, U = 0.3;
  Params p = bare_particle(FlowModel::potential, a, U);
  p.critical_thickness_m = 10e-9;
  p.max_dt_s = 5e-6 / U;
  p.max_time_s = 0.2 / U;
  p.particle_density_kg_m3 = p.liquid_density_kg_m3;
  p.gravity_m_s2 = 0;
  p.set_force(Force::fluid_acceleration, false);
  p.set_force(Force::added_mass, false);
  const EfficiencyResult e = efficiency(p);
  INFO("E_c " << e.collision_efficiency << ", f(1 + a) " << f_of(FlowModel::potential, 1 + a));
  CHECK(e.collision_efficiency < 0.95 * f_of(FlowModel::potential, 1 + a));
}

TEST_CASE("efficiency: interception in the computed Navier-Stokes flow (Re = 10), E_c = "
          "2 max_theta psi(1 + a, theta) within 2 %", "[flow][efficiency][navier_stokes]") {
  // A particle that follows the streamlines reaches r = 1 + a exactly when its streamline
  // crosses that sphere: E_c = 2 psi_max(1 + a) / (U R_b^2), psi_max over theta (the computed
  // flow is not fore-aft symmetric, so not necessarily at the equator). Re = 10: no separation;
  // U = 10 mm/s, a = 0.02: Stokes number 4e-4. The flow is solved into a fresh cache.
  const double a = 0.02, U = 0.01;
  const std::string cache = (std::filesystem::temp_directory_path() /
                             ("bubbledem_efficiency_cache_" + std::to_string(::getpid()))).string();
  ::setenv("BUBBLEDEM_FLOW_CACHE", cache.c_str(), 1);
  Params p = bare_particle(FlowModel::computed, a, U);
  p.max_dt_s = 5e-3;
  p.max_time_s = 40;
  p.particle_density_kg_m3 = p.liquid_density_kg_m3;
  p.gravity_m_s2 = 0;
  const auto flow = make_flow(p);
  EfficiencyResult e = efficiency(p);
  ::unsetenv("BUBBLEDEM_FLOW_CACHE");
  std::filesystem::remove_all(cache);
  double psi_max = 0;
  for (int i = 1; i < 2000; ++i) psi_max = std::max(psi_max, flow->at(1 + a, i * std::numbers::pi / 2000).psi);
  INFO("E_c " << e.collision_efficiency << ", 2 psi_max(1 + a) " << 2 * psi_max << ", Stokes f(1+a) "
              << f_of(FlowModel::stokes, 1 + a) << ", potential " << f_of(FlowModel::potential, 1 + a));
  CHECK(e.collision_efficiency == Approx(2 * psi_max).epsilon(0.02));
  // Between the creeping and the potential flow's (Weber & Paddock 1983: E_c rises with Re).
  CHECK(e.collision_efficiency > f_of(FlowModel::stokes, 1 + a));
  CHECK(e.collision_efficiency < f_of(FlowModel::potential, 1 + a));
}

TEST_CASE("efficiency: interception in the computed flow at Re = 50 within 5 % of Weber & "
          "Paddock's (3/2) a^2 [1 + (3/16) Re / (1 + 0.249 Re^0.56)]",
          "[flow][efficiency][navier_stokes]") {
  // The boundary layer of an intermediate-Re no-slip sphere, which the creeping flow lacks:
  // E_c is 3.8 times Gaudin's 1.5 a^2 here. A neutrally buoyant particle (no gravity) follows
  // the flow at any Stokes number with the liquid's inertia (here 2e-3; a light one would not:
  // m_f Du/Dt and the added mass accelerate it more than the liquid); U = 50 mm/s past
  // R_b = 0.5 mm. docs/flow.md "Validation" has Re 20-400.
  const double a = 0.02, U = 0.05;
  const std::string cache = (std::filesystem::temp_directory_path() /
                             ("bubbledem_wp_cache_" + std::to_string(::getpid()))).string();
  ::setenv("BUBBLEDEM_FLOW_CACHE", cache.c_str(), 1);
  Params p = bare_particle(FlowModel::computed, a, U);
  p.particle_density_kg_m3 = p.liquid_density_kg_m3;
  p.gravity_m_s2 = 0;
  const EfficiencyResult e = efficiency(p);
  ::unsetenv("BUBBLEDEM_FLOW_CACHE");
  std::filesystem::remove_all(cache);
  const double re = e.reynolds;
  const double weber_paddock = 1.5 * a * a * (1 + 3.0 / 16 * re / (1 + 0.249 * std::pow(re, 0.56)));
  INFO("Re " << re << ": E_c " << e.collision_efficiency << ", Weber-Paddock " << weber_paddock
             << ", Gaudin " << 1.5 * a * a << ", " << e.trajectories << " trajectories");
  REQUIRE(re == Approx(50).epsilon(1e-3));
  CHECK(e.collision_efficiency == Approx(weber_paddock).epsilon(0.05));
}

TEST_CASE("efficiency: settling and interception, E_c = [U f(1+a) + w_s (1+a)^2] / (U + w_s), "
          "and its point-particle limit w_s / (U + w_s)", "[flow][efficiency]") {
  // The particle moves with u - w_s e_z, whose flux function psi + w_s rho^2 / 2 is constant on
  // its paths; its radial velocity on r = 1 + a is -cos(theta) [U f(1+a)/(1+a)^2 + w_s], so the
  // grazing path touches at the equator. Gravity raised so that w_s = 3 U at a Stokes number
  // tau (U + w_s) / R_b of 2e-3; a = 0.005 puts the point limit 1 % below the exact value.
  const double a = 0.005, U = 0.02;
  for (FlowModel flow : {FlowModel::stokes, FlowModel::potential}) {
    Params p = bare_particle(flow, a, U);
    const double R = a * p.bubble_radius_m;
    const double tau = 2 * p.particle_density_kg_m3 * R * R / (9 * p.viscosity_Pa_s);
    p.gravity_m_s2 = 3 * U * p.particle_density_kg_m3 /
                     (tau * (p.particle_density_kg_m3 - p.liquid_density_kg_m3));
    p.critical_thickness_m = 10e-9;  // 1 nm at 60 mm/s would need steps below 1 ns
    EfficiencyResult e = efficiency(p);
    const double w = e.settling_speed_m_s;
    REQUIRE(w == Approx(3 * U).epsilon(1e-9));
    const double exact = (U * f_of(flow, 1 + a) + w * (1 + a) * (1 + a)) / (U + w);
    INFO("E_c " << e.collision_efficiency << ", closed form " << exact << ", point limit "
                << w / (U + w) << ", " << e.trajectories << " trajectories");
    CHECK(e.collision_efficiency == Approx(exact).epsilon(0.01));
    CHECK(e.collision_efficiency == Approx(w / (U + w)).epsilon(0.02));
  }
}

TEST_CASE("efficiency: E_c does not depend on the release height once released 8 R_b "
          "upstream, for an inertial particle released with the liquid's velocity plus its "
          "settling velocity", "[flow][efficiency]") {
  // R_p = 25 um, rho_p = 3300: Stokes number 0.09 at U = 0.1 m/s, w_s = 3.1 mm/s. Inertia makes
  // Psi_p drift along the approach by O(St R_b / z0): released at 3, 4, 8, 16, 32 R_b, E_c is
  // 0.03801, 0.03827, 0.03848, 0.03853, 0.03856 (docs/flow.md, "Release").
  Params p = bare_particle(FlowModel::stokes, 0.05, 0.1);
  p.release_height_bubble_radii = 8;
  const EfficiencyResult near = efficiency(p);
  p.release_height_bubble_radii = 16;
  const EfficiencyResult far = efficiency(p);
  INFO("E_c " << near.collision_efficiency << " released at 8 R_b, " << far.collision_efficiency
              << " at 16 R_b; x_g " << near.grazing_offset_m * 1e6 << ", "
              << far.grazing_offset_m * 1e6 << " um");
  CHECK(near.grazing_offset_m != Approx(far.grazing_offset_m).epsilon(0.02));  // psi differs...
  CHECK(near.collision_efficiency == Approx(far.collision_efficiency).epsilon(0.005));  // ...E_c not
}

TEST_CASE("efficiency: the correlations at their definitions", "[flow][efficiency]") {
  EfficiencyCorrelations c = efficiency_correlations(50e-6, 500e-6, 100);
  CHECK(c.sutherland == Approx(0.3));
  CHECK(c.gaudin == Approx(0.015));
  CHECK(c.yoon_luttrell == Approx((1.5 + 4 * std::pow(100, 0.72) / 15) * 0.01));
  CHECK(c.weber_paddock == Approx(0.015 * (1 + 3.0 / 16 * 100 / (1 + 0.249 * std::pow(100, 0.56)))));
  CHECK_FALSE(c.gse.has_value());
  CHECK_FALSE(c.gse_note.empty());
}
