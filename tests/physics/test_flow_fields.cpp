// The analytic flows past the bubble (docs/flow.md): continuity, the boundary conditions, the
// far field and its sign, the vorticity against a finite-difference curl, and the terminal
// rise velocity.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>

#include <cmath>
#include <numbers>
#include <vector>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/flow_fields.hpp"
#include "bubbledem/physics/force_model.hpp"
#include "bubbledem/physics/model.hpp"
#include "physics/film/film_law.hpp"

using namespace bubbledem;
using Kind = AnalyticFlow::Kind;
using Catch::Matchers::Contains;
using Eigen::Vector3d;

namespace {

const Kind kKinds[] = {Kind::stokes, Kind::hadamard, Kind::potential};
const double kU = 0.2, kRb = 5e-4;  // SI: liquid_motion's dimensional frame

// d(component i of the liquid velocity)/d(x_j), central differences.
Eigen::Matrix3d velocity_gradient(const AnalyticFlow& f, const Vector3d& x) {
  const double h = 1e-6 * kRb;
  Eigen::Matrix3d g;
  for (int j = 0; j < 3; ++j) {
    Vector3d d = Vector3d::Zero();
    d(j) = h;
    g.col(j) = (liquid_motion(f, kU, kRb, x + d).velocity_m_s -
                liquid_motion(f, kU, kRb, x - d).velocity_m_s) / (2 * h);
  }
  return g;
}

std::vector<Vector3d> probe_points() {
  std::vector<Vector3d> pts;
  for (double r : {1.05, 1.5, 3.0})
    for (double theta_deg : {20.0, 70.0, 110.0, 160.0})
      for (double phi : {0.3, 2.0}) {
        double t = theta_deg * std::numbers::pi / 180;
        pts.push_back(r * kRb * Vector3d(std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi),
                                         std::cos(t)));
      }
  return pts;
}

}  // namespace

TEST_CASE("flow: every analytic field is divergence-free and its vorticity is the curl of its "
          "velocity", "[flow]") {
  for (Kind k : kKinds) {
    AnalyticFlow f(k);
    for (const Vector3d& x : probe_points()) {
      Eigen::Matrix3d g = velocity_gradient(f, x);
      INFO(f.name() << " at " << x.transpose() / kRb);
      // Velocity gradients are of order U / R_b = 400 1/s.
      CHECK(std::abs(g.trace()) < 1e-6 * kU / kRb);
      Vector3d curl(g(2, 1) - g(1, 2), g(0, 2) - g(2, 0), g(1, 0) - g(0, 1));
      Vector3d spin = liquid_motion(f, kU, kRb, x).spin_rad_s;
      CHECK((2 * spin - curl).norm() < 1e-6 * kU / kRb);
    }
  }
}

TEST_CASE("flow: the stream function gives the velocity with the documented signs", "[flow]") {
  // u_r = -psi_theta / (r^2 sin theta), u_theta = psi_r / (r sin theta), numerically.
  const double h = 1e-6;
  for (Kind k : kKinds) {
    AnalyticFlow f(k);
    for (double r : {1.2, 2.0, 5.0})
      for (double t : {0.4, 1.3, 2.5}) {
        FlowLocal l = f.at(r, t);
        double psi_t = (f.at(r, t + h).psi - f.at(r, t - h).psi) / (2 * h);
        double psi_r = (f.at(r + h, t).psi - f.at(r - h, t).psi) / (2 * h);
        CHECK(l.u_r == Approx(-psi_t / (r * r * std::sin(t))).epsilon(1e-7));
        CHECK(l.u_theta == Approx(psi_r / (r * std::sin(t))).epsilon(1e-7));
        CHECK(l.psi >= 0);
      }
  }
}

TEST_CASE("flow: boundary conditions on the bubble and the uniform stream far away", "[flow]") {
  for (Kind k : kKinds) {
    AnalyticFlow f(k);
    INFO(f.name());
    for (double t : {0.2, 1.0, 1.5707963, 2.7}) {
      CHECK(std::abs(f.at(1, t).u_r) < 1e-15);  // no flow through the surface
      CHECK(std::abs(f.at(1, t).psi) < 1e-15);
      // Far away the liquid streams downwards at U: u_r -> -cos, u_theta -> sin.
      FlowLocal far = f.at(1e5, t);
      CHECK(std::abs(far.u_r + std::cos(t)) < 2e-5);
      CHECK(std::abs(far.u_theta - std::sin(t)) < 2e-5);
    }
  }
  // In world axes, far upstream and far to the side: u = -U e_z.
  Vector3d u = liquid_motion(AnalyticFlow(Kind::stokes), kU, kRb, Vector3d(0, 0, 1e5 * kRb)).velocity_m_s;
  CHECK((u - Vector3d(0, 0, -kU)).norm() < 1e-4 * kU);
  u = liquid_motion(AnalyticFlow(Kind::potential), kU, kRb, Vector3d(1e5 * kRb, 0, 0)).velocity_m_s;
  CHECK((u - Vector3d(0, 0, -kU)).norm() < 1e-4 * kU);
  // Stokes: no slip, u_theta = 0 on the surface; potential: 3/2 U at the equator.
  for (double t : {0.2, 1.0, 2.7}) CHECK(std::abs(AnalyticFlow(Kind::stokes).at(1, t).u_theta) < 1e-15);
  CHECK(AnalyticFlow(Kind::potential).at(1, std::numbers::pi / 2).u_theta == Approx(1.5));
  CHECK(AnalyticFlow(Kind::hadamard).at(1, std::numbers::pi / 2).u_theta == Approx(0.5));
}

TEST_CASE("flow: zero shear stress on the clean (hadamard) surface, not on the no-slip one",
          "[flow]") {
  // tau_r_theta / mu = r d/dr(u_theta / r) + (1/r) du_r/dtheta, by finite differences at r = 1.
  auto shear = [](const AnalyticFlow& f, double t) {
    const double h = 1e-5;
    double d_r = (f.at(1 + h, t).u_theta / (1 + h) - f.at(1 - h, t).u_theta / (1 - h)) / (2 * h);
    double d_t = (f.at(1, t + h).u_r - f.at(1, t - h).u_r) / (2 * h);
    return d_r + d_t;
  };
  for (double t : {0.3, 1.2, 2.2}) {
    CHECK(std::abs(shear(AnalyticFlow(Kind::hadamard), t)) < 1e-8);
    // Stokes' surface shear is +3 sin(theta) / 2 in units of mu U / R_b (along e_theta).
    CHECK(shear(AnalyticFlow(Kind::stokes), t) == Approx(1.5 * std::sin(t)).epsilon(1e-6));
  }
  // Potential flow is irrotational.
  for (double r : {1.0, 1.7, 4.0}) CHECK(std::abs(AnalyticFlow(Kind::potential).at(r, 1.1).vorticity_phi) < 1e-14);
}

TEST_CASE("flow: the terminal rise velocity of a 1 mm bubble, 0.11 m/s immobile and 0.31 m/s "
          "mobile", "[flow]") {
  Params p;
  p.bubble_radius_m = 0.5e-3;
  const double immobile = terminal_rise_velocity_m_s(p);
  p.bubble_surface = BubbleSurface::mobile;
  const double mobile = terminal_rise_velocity_m_s(p);
  CHECK(immobile == Approx(0.11).epsilon(0.05));
  CHECK(mobile == Approx(0.31).epsilon(0.05));
  // The force balance itself, to the bisection's precision.
  const double R = p.bubble_radius_m, rho = p.liquid_density_kg_m3, nu = p.viscosity_Pa_s / rho;
  for (auto [s, U] : {std::pair{BubbleSurface::immobile, immobile}, {BubbleSurface::mobile, mobile}}) {
    double drag = 0.5 * rho * U * U * drag_coefficient(s, 2 * R * U / nu) * std::numbers::pi * R * R;
    CHECK(drag == Approx(rho * p.gravity_m_s2 * 4.0 / 3 * std::numbers::pi * R * R * R).epsilon(1e-9));
  }
  // The laws' limits: Stokes 24/Re and Hadamard-Rybczynski 16/Re; Levich's 48/Re.
  CHECK(drag_coefficient(BubbleSurface::immobile, 1e-4) == Approx(24e4).epsilon(1e-3));
  CHECK(drag_coefficient(BubbleSurface::mobile, 1e-4) == Approx(16e4).epsilon(1e-3));
  CHECK(drag_coefficient(BubbleSurface::mobile, 1e6) == Approx(48e-6).epsilon(1e-2));
  p.rise_velocity_m_s = 0.25;
  CHECK(rise_velocity_m_s(p) == 0.25);
}

TEST_CASE("flow: make_flow builds the analytic fields, none for quiescent, and the computed "
          "one at the bubble's Reynolds number, refused outside [1, 400]", "[flow]") {
  Params p;
  CHECK(make_flow(p) == nullptr);
  p.flow_model = FlowModel::hadamard;
  REQUIRE(make_flow(p) != nullptr);
  CHECK(make_flow(p)->name() == "hadamard");
  p.flow_model = FlowModel::computed;
  p.rise_velocity_m_s = 5e-4;  // Re = 2 R_b U / nu = 0.5
  CHECK_THROWS_WITH(make_flow(p), Contains("[1, 400]") && Contains("this bubble's is 0.5"));
  CHECK_THROWS_WITH(check_flow(p), Contains("[1, 400]"));
  // Re = 20 past an immobile surface, solved into a fresh cache (BUBBLEDEM_FLOW_CACHE).
  const std::string cache = (std::filesystem::temp_directory_path() /
                             ("bubbledem_flow_cache_" + std::to_string(::getpid()))).string();
  ::setenv("BUBBLEDEM_FLOW_CACHE", cache.c_str(), 1);
  p.rise_velocity_m_s = 0.02;
  check_flow(p);
  const auto flow = make_flow(p);
  ::unsetenv("BUBBLEDEM_FLOW_CACHE");
  REQUIRE(flow != nullptr);
  CHECK(flow->name() == "computed");
  const FlowLocal wall = flow->at(1.0, 1.0), far = flow->at(200.0, 1.0);
  CHECK(std::abs(wall.u_r) < 1e-12);
  CHECK(std::abs(wall.u_theta) < 1e-12);
  CHECK(far.u_r == Approx(-std::cos(1.0)).margin(1e-3));
  CHECK(!std::filesystem::is_empty(cache));
  std::filesystem::remove_all(cache);
}

TEST_CASE("flow: lubrication against a mobile surface is a quarter of Taylor's", "[flow]") {
  Params p;
  p.forces_on.fill(false);
  p.forces_on[static_cast<int>(Force::lubrication)] = true;
  resolve_chemistry(p);
  Gap gap;
  gap.h_m = 1e-6;
  gap.n = Vector3d::UnitZ();
  gap.c = Vector3d(0, 0, p.bubble_radius_m);
  ParticleState s{Vector3d(0, 0, p.bubble_radius_m + 50e-6 + 1e-6), Vector3d::Zero(), Vector3d::Zero()};
  auto lubrication = [&] {
    return assemble_forces(compile(p, make_sphere(100e-6)), s, Eigen::Matrix3d::Identity(), gap,
                           {}, nullptr)
        .damping(Force::lubrication);
  };
  double immobile = lubrication();
  p.bubble_surface = BubbleSurface::mobile;
  double mobile = lubrication();
  CHECK(immobile > 0);
  CHECK(mobile == Approx(immobile / 4).epsilon(1e-12));
}
