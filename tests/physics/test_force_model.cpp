// The force assembly: the 0.5 nm cut-off, the switches, torques at the closest point.
#include <catch2/catch.hpp>
#include <cmath>

#include "bubbledem/physics/model.hpp"
#include "physics/film/film_law.hpp"
#include "physics/forces.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;

namespace {
struct Fixture {
  Params p;
  Derived d;
  ParticleState s{{0, 0, 550e-6}, {0, 0, 0}, {0, 0, 0}};
  Fixture() {
    resolve_chemistry(p);
    d = derive(p, 50e-6);
  }
  ForceAssembly at_gap(double h, const Eigen::Vector3d& c_offset = {0, 0, 0}) {
    Gap g;
    g.h_m = h;
    g.n = Eigen::Vector3d(0, 0, 1);
    g.c = Eigen::Vector3d(0, 0, 500e-6 + h) + c_offset;
    s.x = Eigen::Vector3d(0, 0, 550e-6 + h);
    Model m = compile(p, make_sphere(100e-6));
    return assemble_forces(m, s, Eigen::Matrix3d::Identity(), g, FilmState{}, nullptr);
  }
  double normal(const ForceAssembly& a, Force f) { return a.normal_N[static_cast<int>(f)]; }
};
}  // namespace

TEST_CASE("surface forces are capped at the 0.5 nm cut-off", "[force_model]") {
  Fixture f;
  auto at_cut = f.at_gap(0.5e-9), below = f.at_gap(0.2e-9), above = f.at_gap(0.8e-9);
  for (Force law : {Force::van_der_waals, Force::hydrophobic, Force::double_layer}) {
    CHECK(f.normal(below, law) == Approx(f.normal(at_cut, law)).epsilon(1e-14));
    CHECK(f.normal(above, law) != Approx(f.normal(at_cut, law)).epsilon(1e-3));
  }
  CHECK(f.normal(at_cut, Force::van_der_waals) == Approx(-2.6515151515e-07).epsilon(1e-9));
}

TEST_CASE("switching a force off removes it", "[force_model]") {
  Fixture f;
  f.p.forces_on[static_cast<int>(Force::hydrophobic)] = false;
  f.p.forces_on[static_cast<int>(Force::lubrication)] = false;
  auto a = f.at_gap(50e-9);
  CHECK(f.normal(a, Force::hydrophobic) == 0);
  CHECK(a.damping(Force::lubrication) == 0);
  CHECK(f.normal(a, Force::van_der_waals) < 0);
}

TEST_CASE("net weight at the centre, lubrication only inside h_L", "[force_model]") {
  Fixture f;
  auto far = f.at_gap(200e-6), near = f.at_gap(10e-6);
  double weight = forces::gravity_z_N(50e-6, 3300, 9.8) + forces::buoyancy_z_N(50e-6, 1000, 9.8, 0);
  CHECK(far.F.z() == Approx(weight).epsilon(1e-6));
  CHECK(far.damping(Force::lubrication) == 0);
  CHECK(near.damping(Force::lubrication) ==
        Approx(3.5050827126828272e-06).epsilon(1e-9));
}

TEST_CASE("a force at an off-centre closest point exerts torque (c - x) x F", "[force_model]") {
  Fixture f;
  Eigen::Vector3d offset(10e-6, 0, 0);
  auto a = f.at_gap(20e-9, offset);
  double Fn = f.normal(a, Force::van_der_waals) + f.normal(a, Force::double_layer) +
              f.normal(a, Force::hydrophobic);
  Eigen::Vector3d r = Eigen::Vector3d(0, 0, 500e-6 + 20e-9) + offset - f.s.x;
  Eigen::Vector3d expected = r.cross(Eigen::Vector3d(0, 0, Fn));
  CHECK((a.F.tail<3>() - expected).norm() < 1e-12 * std::abs(Fn) * 1e-5 + 1e-25);
  CHECK(a.contact().J(4) == Approx(-offset.x()));  // (r x n)_y = -r_x for n = z
}
