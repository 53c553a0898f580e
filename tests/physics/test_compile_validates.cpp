// compile(Params, Shape) validates a Params filled by hand, as the README's library use does,
// before anything is built: the key's range, the checks across keys, the flow.
#include <catch2/catch.hpp>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/model.hpp"

using namespace bubbledem;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

// The InputError compile throws for p (fails the test when it compiles).
InputError refusal(const Params& p) {
  const Shape sphere = resolve_shape("sphere", 100e-6);
  try {
    compile(p, sphere);
  } catch (const InputError& e) {
    return e;
  }
  FAIL("compile accepted the parameters");
  return InputError("");
}

}  // namespace

TEST_CASE("compile: the defaults compile", "[compile][validate]") {
  const Params p;
  const Model m = compile(p, resolve_shape("sphere", p.particle_diameter_m));
  CHECK(m.params.hamaker_J.has_value());
}

TEST_CASE("compile: a value out of its key's range is refused with the key, the value in the "
          "key's unit and the range", "[compile][validate]") {
  Params p;
  p.particle_diameter_m = -5e-6;
  const InputError e = refusal(p);
  CHECK(e.key() == "particle.diameter_um");
  CHECK_THAT(e.what(), Equals("particle.diameter_um: value -5 is outside the allowed range (0, inf)"));
}

TEST_CASE("compile: the checks across keys are refused", "[compile][validate]") {
  Params p;
  p.min_dt_s = 1e-4;  // above numerics.max_dt_s = 5e-5 s
  CHECK_THAT(refusal(p).what(),
             Equals("numerics.min_dt_s (0.0001 s) must not exceed numerics.max_dt_s (5e-05 s)"));
  p = Params{};
  p.particle_diameter_m = 1000e-6;  // the bubble's diameter
  CHECK_THAT(refusal(p).what(), Contains("particle.diameter_um = 1000 is not smaller than the "
                                         "bubble's diameter (1000 um)"));
  p = Params{};
  p.release_height_bubble_radii = 1.2;  // within the lubrication range (at least 1.4 R_b)
  CHECK_THAT(refusal(p).what(), Contains("release.height_bubble_radii = 1.2: the release point "
                                         "must be above the bubble's lubrication range"));
}

TEST_CASE("compile: a flow it cannot build is refused with the key", "[compile][validate][flow]") {
  Params p;
  p.flow_model = FlowModel::computed;
  p.rise_velocity_m_s = 5e-4;  // Re = 2 R_b U / nu = 0.5, below the solver's [1, 400]
  InputError e = refusal(p);
  CHECK(e.key() == "flow.model");
  CHECK_THAT(e.message(), Contains("[1, 400]") && Contains("this bubble's is 0.5"));
  p = Params{};
  p.flow_model = FlowModel::stokes;
  p.gravity_m_s2 = 0;  // bubble.rise_velocity_mm_s = "terminal" needs gravity
  e = refusal(p);
  CHECK(e.key() == "bubble.rise_velocity_mm_s");
  CHECK_THAT(e.message(), Contains("\"terminal\" needs gravity"));
}
