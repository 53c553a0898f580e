// The interpolated computed flow (computed_flow.hpp) and its disk cache (flow_cache.hpp).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "bubbledem/physics/computed_flow.hpp"

using namespace bubbledem;

namespace {

const NsGrid kSmallGrid{.n_r = 60, .n_theta = 48};

const ComputedFlow& flow_at_re50(FlowSurface surface) {
  static const ComputedFlow immobile(solve_navier_stokes(50, FlowSurface::immobile, kSmallGrid));
  static const ComputedFlow mobile(solve_navier_stokes(50, FlowSurface::mobile, kSmallGrid));
  return surface == FlowSurface::immobile ? immobile : mobile;
}

std::filesystem::path temp_cache(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           ("bubbledem_flow_cache_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("the computed flow meets the surface conditions exactly and streams uniformly far away",
          "[navier_stokes]") {
  for (FlowSurface surface : {FlowSurface::immobile, FlowSurface::mobile}) {
    const ComputedFlow& f = flow_at_re50(surface);
    for (double th = 0; th <= M_PI; th += M_PI / 37) {
      const FlowLocal s = f.at(1, th);
      CHECK(std::abs(s.psi) < 1e-14);
      CHECK(std::abs(s.u_r) < 1e-14);
      if (surface == FlowSurface::immobile) CHECK(std::abs(s.u_theta) < 1e-14);
      // zero shear: omega = 2 u_theta on r = 1 (to the discretisation's accuracy)
      if (surface == FlowSurface::mobile) CHECK(std::abs(s.vorticity_phi - 2 * s.u_theta) < 0.05);
      const FlowLocal far = f.at(60, th);  // beyond r_max = 50: the uniform stream
      CHECK(std::abs(far.u_r + std::cos(th)) < 1e-12);
      CHECK(std::abs(far.u_theta - std::sin(th)) < 1e-12);
      CHECK(far.vorticity_phi == 0);
    }
    // upstream at r = 20 the flow is within 1 % of the uniform stream
    const FlowLocal up = f.at(20, 0.3);
    CHECK(std::abs(up.u_r + std::cos(0.3)) < 0.01);
  }
}

TEST_CASE("the computed flow is divergence-free, derived from psi and C1 across grid lines",
          "[navier_stokes]") {
  const ComputedFlow& f = flow_at_re50(FlowSurface::immobile);
  const double e = 1e-6;
  for (double r : {1.07, 1.5, 2.3, 4.0, 11.0, 40.0})
    for (double th : {0.05, 0.7, 1.6, 2.5, 3.1}) {
      const FlowLocal c = f.at(r, th);
      // u from psi: u_r = -psi_theta / (r^2 sin), u_theta = psi_r / (r sin)
      const double psi_r = (f.at(r + e, th).psi - f.at(r - e, th).psi) / (2 * e);
      const double psi_t = (f.at(r, th + e).psi - f.at(r, th - e).psi) / (2 * e);
      CHECK(std::abs(c.u_r + psi_t / (r * r * std::sin(th))) < 1e-5 * (1 + std::abs(c.u_r)));
      CHECK(std::abs(c.u_theta - psi_r / (r * std::sin(th))) < 1e-5 * (1 + std::abs(c.u_theta)));
      // div u = (1/r^2) d(r^2 u_r)/dr + (1/(r sin)) d(sin u_theta)/dtheta
      const double div =
          ((r + e) * (r + e) * f.at(r + e, th).u_r - (r - e) * (r - e) * f.at(r - e, th).u_r) /
              (2 * e * r * r) +
          (std::sin(th + e) * f.at(r, th + e).u_theta - std::sin(th - e) * f.at(r, th - e).u_theta) /
              (2 * e * r * std::sin(th));
      CHECK(std::abs(div) < 1e-4);
    }
  // across the grid line theta_j and the node radius r_i: the velocity is continuous
  const NsSolution& s = f.solution();
  for (int i : {3, 20, 41})
    for (int j : {5, 24}) {
      const double r = s.r(i), th = s.theta(j), d = 1e-9;
      const FlowLocal a = f.at(r * (1 - d), th), b = f.at(r * (1 + d), th);
      const FlowLocal c = f.at(r, th - d), g = f.at(r, th + d);
      CHECK(std::abs(a.u_theta - b.u_theta) < 1e-6);
      CHECK(std::abs(c.u_r - g.u_r) < 1e-6);
    }
}

TEST_CASE("the computed flow's velocity derivatives are those of its interpolant, blend "
          "included, on both surfaces", "[navier_stokes][flow_inertia]") {
  // Du/Dt (flow_field.hpp convective_acceleration) uses them: they must be the derivatives of
  // the u the particle feels. Central differences inside a cell (away from its lines, where the
  // interpolant's second derivatives jump), in r and in theta; r = 36, 45 lie in the blend into
  // the uniform stream (r_max^0.9 = 33.8 to r_max = 50).
  for (FlowSurface surface : {FlowSurface::immobile, FlowSurface::mobile}) {
    const ComputedFlow& f = flow_at_re50(surface);
    const double e = 1e-7;
    for (double r : {1.013, 1.2, 2.71, 7.3, 36.0, 45.0})
      for (double th : {0.031, 0.83, 1.57, 2.61, 3.11}) {
        const FlowLocal c = f.at(r, th);
        const FlowLocal rp = f.at(r + e, th), rm = f.at(r - e, th);
        const FlowLocal tp = f.at(r, th + e), tm = f.at(r, th - e);
        INFO("r " << r << ", theta " << th);
        const double tol = 1e-5 * (1 + std::abs(c.u_r) + std::abs(c.u_theta));
        CHECK(std::abs(c.du_r_dr - (rp.u_r - rm.u_r) / (2 * e)) < tol);
        CHECK(std::abs(c.du_theta_dr - (rp.u_theta - rm.u_theta) / (2 * e)) < tol);
        CHECK(std::abs(c.du_r_dtheta - (tp.u_r - tm.u_r) / (2 * e)) < tol);
        CHECK(std::abs(c.du_theta_dtheta - (tp.u_theta - tm.u_theta) / (2 * e)) < tol);
      }
    // beyond r_max the uniform stream: u_r = -cos, u_theta = sin
    const FlowLocal far = f.at(60, 0.7);
    CHECK(far.du_r_dr == Approx(0).margin(1e-14));
    CHECK(far.du_r_dtheta == Approx(std::sin(0.7)).epsilon(1e-12));
    CHECK(far.du_theta_dtheta == Approx(std::cos(0.7)).epsilon(1e-12));
  }
}

TEST_CASE("at Re = 1 the computed psi is the creeping flow's scaled by the drag ratio",
          "[navier_stokes]") {
  // Proudman & Pearson (1957): near the sphere psi = (1 + 3 Re/16) psi_Stokes + O(Re) terms
  // proportional to sin^2 cos (odd fore-aft) + O(Re^2 ln Re), and 1 + 3 Re/16 is the drag's
  // ratio to Stokes'. So at theta = pi/2, and in the fore-aft mean, psi / psi_creeping is
  // C_D / C_D,creeping: checked within 2.5 % (the O(Re^2 ln Re) terms are 4 % of the drag at Re = 1).
  for (FlowSurface surface : {FlowSurface::immobile, FlowSurface::mobile}) {
    const ComputedFlow f(solve_navier_stokes(1, surface, kSmallGrid));
    const bool rigid = surface == FlowSurface::immobile;
    const double ratio = f.figures().drag_coefficient / (rigid ? 24.0 : 16.0);
    for (double r : {1.2, 1.5, 2.0})
      for (double th : {0.6, 1.0, M_PI / 2}) {
        const double fr = rigid ? r * r - 1.5 * r + 0.5 / r : r * r - r;
        const double closed = 0.5 * std::sin(th) * std::sin(th) * fr;
        const double mean = 0.5 * (f.at(r, th).psi + f.at(r, M_PI - th).psi);
        INFO(to_string(surface) << " r " << r << " theta " << th << ": fore-aft mean psi " << mean
                                << ", creeping " << closed << ", drag ratio " << ratio);
        CHECK(mean / closed == Approx(ratio).epsilon(0.025));
        CHECK(std::abs(mean / closed - 1) > 0.05);  // inertia is there: not creeping flow
      }
  }
}

TEST_CASE("a corrupt or truncated flow cache is detected, solved again and rewritten",
          "[navier_stokes]") {
  const auto dir = temp_cache("corrupt");
  const NsGrid g{.n_r = 40, .n_theta = 32};
  const CachedSolution first = cached_navier_stokes(10, FlowSurface::immobile, g, dir);
  CHECK(first.outcome == CacheOutcome::solved);
  REQUIRE(std::filesystem::exists(first.file));
  const std::string good = slurp(first.file);
  const CachedSolution again = cached_navier_stokes(10, FlowSurface::immobile, g, dir);
  CHECK(again.outcome == CacheOutcome::loaded);
  CHECK(again.solution.psi == first.solution.psi);
  CHECK(again.solution.omega == first.solution.omega);

  std::string bad = good;
  bad[bad.size() / 2] ^= 0x10;  // one flipped bit in psi or omega
  std::ofstream(first.file, std::ios::binary) << bad;
  const CachedSolution flipped = cached_navier_stokes(10, FlowSurface::immobile, g, dir);
  CHECK(flipped.outcome == CacheOutcome::replaced);
  CHECK(flipped.problem.find("checksum") != std::string::npos);
  CHECK(flipped.solution.psi == first.solution.psi);
  CHECK(slurp(first.file).size() == good.size());
  CHECK(cached_navier_stokes(10, FlowSurface::immobile, g, dir).outcome == CacheOutcome::loaded);

  std::ofstream(first.file, std::ios::binary) << good.substr(0, good.size() - 100);
  const CachedSolution cut = cached_navier_stokes(10, FlowSurface::immobile, g, dir);
  CHECK(cut.outcome == CacheOutcome::replaced);
  CHECK(cut.solution.omega == first.solution.omega);
  CHECK(decode_ns_solution(slurp(first.file), nullptr).has_value());
  CHECK_FALSE(decode_ns_solution(good.substr(0, 20), nullptr).has_value());
  // another key never answers: a different Re is another file
  CHECK(flow_cache_file(dir, 10, FlowSurface::immobile, g) !=
        flow_cache_file(dir, 10.5, FlowSurface::immobile, g));
  // a cache directory that cannot be made (below a regular file): solved, not written
  const CachedSolution unwritable = cached_navier_stokes(10, FlowSurface::immobile, g, first.file / "sub");
  CHECK(unwritable.outcome == CacheOutcome::solved);
  CHECK(unwritable.solution.psi == first.solution.psi);
  std::filesystem::remove_all(dir);
}
