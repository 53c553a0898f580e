// The rows a kept run takes from the shared free-settling prefix (settle_freely, computed at
// x0 = 0 and moved to the run's offset): their gap and the forces' normal components are
// the run's own, at its offset.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "bubbledem/config.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "trajectory_helpers.hpp"

using namespace bubbledem;

namespace {

size_t idx(Force f) { return static_cast<size_t>(f); }
double weight_N(const Model& m) { return m.derived.mass_kg * m.params.gravity_m_s2; }

// The rows of r above the prefix's end, z > R_b + h_L + 2 R_circ, but the release row.
std::vector<Sample> prefix_rows(const Model& m, const TrajectoryResult& r) {
  const double z_end = m.params.bubble_radius_m + m.derived.h_L + 2 * m.circumscribed_radius_m();
  std::vector<Sample> out;
  for (size_t i = 1; i < r.samples.size() && r.samples[i].x.z() > z_end; ++i) out.push_back(r.samples[i]);
  return out;
}

// The prefix rows of the run from x0 to D: from the shared prefix (start), measured at the
// offset or not, or released at x0 itself (no start).
std::vector<Sample> rows_of(const Model& m, double x0_m, const SettledStart* start, bool offset) {
  RunSpec spec = run_spec_at(x0_m, 0, StopAt::rupture);
  spec.offset_prefix_rows = offset;
  std::vector<Sample> rows = prefix_rows(m, run_trajectory(m, spec, nullptr, start));
  REQUIRE(rows.size() > 100);
  return rows;
}

// A shape's model at the defaults, and its shared prefix.
struct Settled {
  explicit Settled(const char* shape)
      : p(test::params_with({})), m(compile(p, resolve_shape(shape, p.particle_diameter_m))),
        start(settle_freely(m)) {}
  Params p;
  Model m;
  SettledStart start;
};

}  // namespace

TEST_CASE("a kept run's rows from the shared prefix: the sphere's gap |x| - R_b - R and the "
          "normal components of its weight and drag at its own offset",
          "[run]") {
  const Settled c("sphere");
  const Params& p = c.p;
  const Model& m = c.m;
  const std::vector<Sample> rows = rows_of(m, 344e-6, &c.start, true);
  const double R = m.derived.R, weight = weight_N(m);
  const double stokes = 6 * std::numbers::pi * p.viscosity_Pa_s * R;
  for (const Sample& s : rows) {
    const Eigen::Vector3d n = s.x.normalized();
    CHECK(s.h_m == Approx(s.x.norm() - p.bubble_radius_m - R).epsilon(1e-9));
    CHECK(s.normal_N[idx(Force::gravity)] == Approx(-weight * n.z()).epsilon(1e-9));
    CHECK(s.normal_N[idx(Force::drag)] == Approx(-stokes * n.dot(s.v)).epsilon(1e-6));
  }
  // A search's outcome run keeps the prefix's own (x0 = 0: a gap smaller by up to 35 % here).
  const std::vector<Sample> plain = rows_of(m, 344e-6, &c.start, false);
  REQUIRE(plain.size() == rows.size());
  CHECK(plain.back().h_m < 0.9 * rows.back().h_m);
}

TEST_CASE("a kept run's rows from the shared prefix equal a run released at its offset, for a "
          "polyhedron",
          "[run]") {
  const Settled c("irregular-e");
  const std::vector<Sample> rows = rows_of(c.m, 250e-6, &c.start, true);
  const std::vector<Sample> fresh = rows_of(c.m, 250e-6, nullptr, true);
  REQUIRE(fresh.size() == rows.size());
  // Not to the bit: the runs' steps round differently (their times differ by ~1e-8), a step's
  // forces act along its start's normal, and the run released off the axis drifts sideways
  // by ~1e-5 of its speed (the steps about the bubble centre); the prefix's own rows, before
  // they were remeasured, were 30 % off here in the gap.
  for (size_t i = 0; i < rows.size(); ++i) {
    CAPTURE(i);
    REQUIRE(rows[i].t_s == Approx(fresh[i].t_s).epsilon(1e-6));
    CHECK(rows[i].h_m == Approx(fresh[i].h_m).epsilon(1e-5));
    for (Force f : {Force::gravity, Force::buoyancy, Force::drag})
      CHECK(std::abs(rows[i].normal_N[idx(f)] - fresh[i].normal_N[idx(f)]) / weight_N(c.m) == Approx(0).margin(1e-4));
  }
}
