// The surface film model on a cube (issue 6, item 5): a rounded vertex against a flat face at
// the same gap, by the ratio of the closed forms, and a cube that lands on a vertex ruptures
// its film sooner than one that lands on a face.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "bubbledem/config.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "physics/forces.hpp"
#include "bubbledem/physics/gap.hpp"
#include "physics/sei.hpp"
#include "physics/sei_fixtures.hpp"

using namespace bubbledem;
using Catch::Detail::Approx;

namespace {
using sei_test::a_face_normal;
using sei_test::a_vertex;
using sei_test::centre_at_gap;
using sei_test::pointing_down;
using sei_test::quat_setting;
using sei_test::R_b;
using sei_test::r_e;
using sei_test::table2_laws;

}  // namespace

TEST_CASE("a rounded vertex against a flat face at the same gap: forces by R*_v / R_b",
          "[surface]") {
  Shape cube = resolve_shape("cube", 100e-6);
  SurfaceGeometry g = make_surface_geometry(cube, r_e);
  const double R_v = r_e * R_b / (r_e + R_b);  // sphere r_e against sphere R_b
  for (double h : {5e-9, 20e-9, 60e-9}) {
    INFO("h = " << h);
    Eigen::Quaterniond qv = pointing_down(a_vertex(cube)), qf = pointing_down(a_face_normal(cube));
    SeiResult v = integrate_surface(g, table2_laws(), qv.toRotationMatrix(),
                                    centre_at_gap(cube, qv, h), R_b);
    SeiResult f = integrate_surface(g, table2_laws(), qf.toRotationMatrix(),
                                    centre_at_gap(cube, qf, h), R_b);
    INFO("leaves vertex " << v.leaves << ", face " << f.leaves);
    // Face: plate against sphere, F = 2 pi R_b E(h); vertex: F = 2 pi R_v E(h).
    for (int l : {0, 2}) {
      CHECK(f.force[l].z() == Approx(2 * std::numbers::pi * R_b *
                                     (l == 0 ? -8.75e-21 : -2.62e-19) /
                                     (12 * std::numbers::pi * h * h))
                                  .epsilon(0.02));
      CHECK(v.force[l].z() / f.force[l].z() == Approx(R_v / R_b).epsilon(0.03));
    }
    // The double layer reaches 7 Debye lengths: beyond about 10 nm its zone on a vertex of
    // r_e = 2 um spills over the vertex's normal cone onto the edges, where the sphere's
    // closed form no longer holds (docs/surface_model.md); check it where it does.
    if (h < 10e-9) CHECK(v.force[1].z() / f.force[1].z() == Approx(R_v / R_b).epsilon(0.03));
    // (Their squeeze films: tests/physics/test_squeeze_film.cpp.)
  }
}

TEST_CASE("a cube landing on a vertex ruptures its film before the same cube landing on a face",
          "[surface]") {
  Shape cube = resolve_shape("cube", 100e-6);
  auto run = [&](const Eigen::Vector3d& down) {
    Params p;
    for (std::string s : {std::string("shape.name=\"cube\""), std::string("film.model=\"surface\""),
                          std::string("run.stop_at=\"D\""), std::string("release.x0_um=20"),
                          quat_setting(pointing_down(down))})
      apply_setting(p, s);
    validate(p);
    return run_trajectory(p, cube);
  };
  TrajectoryResult vertex = run(a_vertex(cube)), face = run(a_face_normal(cube));
  REQUIRE(vertex.events.B);
  REQUIRE(vertex.events.D);
  REQUIRE(face.events.B);
  double drain_vertex = vertex.events.D->t_s - vertex.events.B->t_s;
  INFO("B to D: vertex " << drain_vertex << " s, face "
                         << (face.events.D ? face.events.D->t_s - face.events.B->t_s : -1) << " s");
  INFO("steps vertex " << vertex.steps << " (" << vertex.wall_time_s << " s), face " << face.steps
                       << " (" << face.wall_time_s << " s)");
  if (face.events.D) CHECK(drain_vertex < face.events.D->t_s - face.events.B->t_s);
  CHECK(vertex.events.D->t_s < (face.events.D ? face.events.D->t_s : face.events.end->t_s));
  INFO("face end: " << end_reason_name(face.end_reason));
  WARN("face end " << end_reason_name(face.end_reason) << "; B to D: vertex " << drain_vertex << " s; face "
                         << (face.events.D ? face.events.D->t_s - face.events.B->t_s : -1) << " s");
}

TEST_CASE("SEI leaves and results against refine_fraction (prints; docs/surface_model.md)", "[.scan]") {
  Shape cube = resolve_shape("cube", 100e-6);
  SurfaceGeometry g = make_surface_geometry(cube, r_e);
  for (double fr : {0.3, 0.5, 1.0, 2.0})
    for (double h : {5e-9, 60e-9, 300e-9}) {
      SeiSettings st;
      st.refine_fraction = fr;
      Eigen::Quaterniond qv = pointing_down(a_vertex(cube)), qf = pointing_down(a_face_normal(cube));
      SeiResult v = integrate_surface(g, table2_laws(), qv.toRotationMatrix(), centre_at_gap(cube, qv, h), R_b, st);
      SeiResult f = integrate_surface(g, table2_laws(), qf.toRotationMatrix(), centre_at_gap(cube, qf, h), R_b, st);
      std::printf("fr %.1f h %.0e vertex leaves %ld evals %ld Fz %.5e Reff %.5e | face leaves %ld evals %ld Fz %.5e Reff %.5e\n", fr, h,
                  v.leaves, v.evaluations, v.force[2].z(), v.lubrication_radius_m, f.leaves, f.evaluations, f.force[2].z(), f.lubrication_radius_m);
    }
}
