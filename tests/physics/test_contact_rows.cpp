// The contact rows of a step (force_model.hpp, film/film_law.hpp): what each film law appends,
// their sum into the 6x6 system, the step-size limits over every row, each damper at its own
// row's velocity.
#include <catch2/catch.hpp>
#include <cmath>

#include "bubbledem/physics/model.hpp"
#include "bubbledem/physics/step.hpp"
#include "physics/film/film_law.hpp"
#include "physics/step_control.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;
using Eigen::Vector3d;

namespace {

// A sphere of d = 100 um at gap h above the top of the bubble.
struct Sphere {
  Params p;
  Sphere() { resolve_chemistry(p); }
  ForceAssembly at_gap(double h, FilmState film = {}) const {
    Model m = compile(p, make_sphere(100e-6));
    Gap g;
    g.h_m = h;
    g.n = Vector3d::UnitZ();
    g.c = Vector3d(0, 0, p.bubble_radius_m + h);
    ParticleState s{Vector3d(0, 0, p.bubble_radius_m + h + 50e-6), Vector3d::Zero(),
                    Vector3d::Zero()};
    return assemble_forces(m, s, Eigen::Matrix3d::Identity(), g, film, nullptr);
  }
};

ContactRow approaching_row(double h, const Vector3d& point) {
  return ContactRow::at_point(point, Vector3d::UnitZ(), Vector3d::Zero(), h, FilmState{});
}

}  // namespace

TEST_CASE("the paper's film is one row at the closest point, the attached film one too",
          "[contact_rows]") {
  Sphere s;
  ForceAssembly a = s.at_gap(200e-9);
  REQUIRE(a.rows.size() == 1);
  const ContactRow& row = a.contact();
  CHECK(row.tracks_gap);
  CHECK(row.gap_m == 200e-9);
  CHECK(row.radius_m == Approx(compile(s.p, make_sphere(100e-6)).derived.R_star));
  CHECK(row.damping(Force::lubrication) > 0);
  // C is the row's J^T c J: for a head-on row, c in the (z, z) entry alone.
  CHECK(a.C(2, 2) == Approx(row.damping(Force::lubrication)).epsilon(1e-15));
  CHECK(a.C.norm() == Approx(std::abs(a.C(2, 2))).epsilon(1e-15));
  // Past alpha = theta / 2 the capillary force stiffens with the penetration (forces.hpp).
  ForceAssembly attached = s.at_gap(-10e-9, FilmState{true, 0.7});
  REQUIRE(attached.rows.size() == 1);
  CHECK(attached.contact().film.attached);
  CHECK(attached.contact().stiffness_N_m[static_cast<int>(Force::capillary)] > 0);
  CHECK(attached.contact().damping(Force::lubrication) == 0);
}

TEST_CASE("the surface law's polyhedron has a squeeze-film row and a contact row",
          "[contact_rows]") {
  Params p;
  p.film_model = FilmModel::surface;
  resolve_chemistry(p);
  Shape cube = resolve_shape("cube", 100e-6);
  Model m = compile(p, cube);
  State st = initial_state(m, Vector3d(0, 0, p.bubble_radius_m + 100e-6));
  ForceAssembly a = assemble_forces(m, st.particle(), st.rotation(), st.gap, st.film,
                                    st.film_workspace.get());
  REQUIRE(a.rows.size() == 2);
  CHECK_FALSE(a.rows[0].tracks_gap);  // the squeeze film's resultant: a damping only
  CHECK(a.rows[0].damping(Force::lubrication) > 0);
  CHECK(a.rows[0].radius_m > 0);
  CHECK(a.rows[1].tracks_gap);
  CHECK(&a.contact() == &a.rows[1]);
  CHECK(a.rows[1].gap_m == st.gap.h_m);
}

TEST_CASE("the film's step-size limit is taken over every row that tracks a gap",
          "[contact_rows]") {
  Params p;
  resolve_chemistry(p);
  Derived d = derive(p, 50e-6);
  ForceAssembly a;
  // Two contact points 20 um apart in x, gaps 1 um and 0.2 um; the particle moves down at
  // 1 mm/s: each row's film limit is gap_fraction (h - h_crit) / v.
  a.rows.push_back(approaching_row(1e-6, Vector3d(-10e-6, 0, 0)));
  a.rows.push_back(approaching_row(0.2e-6, Vector3d(10e-6, 0, 0)));
  Vec6 u = Vec6::Zero();
  u(2) = -1e-3;
  double v = 1e-3, expected = p.gap_fraction * (0.2e-6 - d.h_crit) / v;
  CHECK(adaptive_dt(p, d, a, u, 0) == Approx(expected).epsilon(1e-12));
  a.rows[1].tracks_gap = false;  // a row without a gap of its own sets no film limit
  CHECK(adaptive_dt(p, d, a, u, 0) == Approx(p.gap_fraction * (1e-6 - d.h_crit) / v).epsilon(1e-12));
}

TEST_CASE("each damper acts at its own row's velocity", "[contact_rows]") {
  Params p;
  resolve_chemistry(p);
  Derived d = derive(p, 50e-6);
  ForceAssembly a;
  a.rows.push_back(approaching_row(1e-6, Vector3d(10e-6, 0, 0)));
  a.rows.back().damping_N_s_m[static_cast<int>(Force::lubrication)] = 2e-6;
  a.rows.push_back(approaching_row(1e-6, Vector3d(-10e-6, 0, 0)));
  a.rows.back().damping_N_s_m[static_cast<int>(Force::contact)] = 3e-6;
  sum_rows(a);
  // Spinning about y at 10 rad/s: the point at +x moves down at 0.1 mm/s, the one at -x up.
  Vec6 u = Vec6::Zero();
  u(4) = 10;
  auto out = normal_components(a, u, Vector3d::UnitZ(), d, p);
  CHECK(out[static_cast<int>(Force::lubrication)] == Approx(2e-6 * 1e-4).epsilon(1e-12));
  CHECK(out[static_cast<int>(Force::contact)] == Approx(-3e-6 * 1e-4).epsilon(1e-12));
  // The system's damping: sum of c J^T J; its torque on the spin is c r^2 summed.
  CHECK(a.C(4, 4) == Approx((2e-6 + 3e-6) * 1e-10).epsilon(1e-12));
}
