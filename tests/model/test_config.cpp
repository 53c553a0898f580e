// Experiment files and --set: unknown keys, ranges, NaN, types, and the round trip.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"

using namespace bubbledem;
using Catch::Matchers::Contains;

namespace {
std::string temp_file(const std::string& name, const std::string& text) {
  auto path = std::filesystem::temp_directory_path() / ("bubbledem_test_" + name);
  std::ofstream(path) << text;
  return path.string();
}
}  // namespace

TEST_CASE("a key=value setting converts units to SI", "[config]") {
  Params p;
  apply_setting(p, "particle.diameter_um=80");
  apply_setting(p, "bubble.potential_mV=-30");
  apply_setting(p, "forces.drag=false");
  apply_setting(p, "numerics.mode=fixed");
  apply_setting(p, "shape.name=irregular-a");
  CHECK(p.particle_diameter_m == Approx(80e-6));
  CHECK(p.bubble_potential_V == Approx(-0.03));
  CHECK_FALSE(p.on(Force::drag));
  CHECK(p.mode == StepMode::fixed);
  CHECK(p.shape == "irregular-a");
}

TEST_CASE("an unknown key is rejected with the nearest valid key", "[config]") {
  Params p;
  CHECK_THROWS_WITH(apply_setting(p, "particle.diameter=80"),
                    Contains("unknown key 'particle.diameter'") &&
                        Contains("did you mean 'particle.diameter_um'"));
  CHECK_THROWS_WITH(apply_setting(p, "forces.lubricaton=false"),
                    Contains("did you mean 'forces.lubrication'"));
}

TEST_CASE("out-of-range values name the key and the allowed range", "[config]") {
  Params p;
  CHECK_THROWS_WITH(apply_setting(p, "particle.diameter_um=-5"),
                    Contains("particle.diameter_um") && Contains("(0, inf)"));
  CHECK_THROWS_WITH(apply_setting(p, "liquid.viscosity_Pa_s=0"), Contains("liquid.viscosity_Pa_s"));
  CHECK_THROWS_WITH(apply_setting(p, "chemistry.contact_angle_deg=180"),
                    Contains("(0, 180)"));
  CHECK_THROWS_WITH(apply_setting(p, "chemistry.contact_angle_deg=0"), Contains("(0, 180)"));
  CHECK_THROWS_WITH(apply_setting(p, "release.posture=12"), Contains("[0, 11]"));
  CHECK_THROWS_WITH(apply_setting(p, "contact.restitution=1.5"), Contains("contact.restitution"));
}

TEST_CASE("NaN, infinities and wrong types are rejected", "[config]") {
  Params p;
  CHECK_THROWS_WITH(apply_setting(p, "bubble.radius_um=nan"), Contains("finite"));
  CHECK_THROWS_WITH(apply_setting(p, "bubble.potential_mV=inf"), Contains("finite"));
  CHECK_THROWS_WITH(apply_setting(p, "bubble.radius_um=big"), Contains("expected a number"));
  CHECK_THROWS_WITH(apply_setting(p, "forces.drag=1"), Contains("true or false"));
  CHECK_THROWS_WITH(apply_setting(p, "numerics.mode=fast"), Contains("\"adaptive\""));
  CHECK_THROWS_AS(apply_setting(p, "no_equals_sign"), InputError);
}

TEST_CASE("experiment files: nested tables, line numbers in errors", "[config]") {
  Params p;
  apply_experiment_file(p, temp_file("ok.toml", "[particle]\ndiameter_um = 120\n"
                                                "[chemistry]\ncontact_angle_deg = 35.6\n"));
  CHECK(p.particle_diameter_m == Approx(120e-6));
  CHECK_THROWS_WITH(apply_experiment_file(p, temp_file("bad.toml", "[particle]\n\ndensty_kg_m3 = 1\n")),
                    Contains(":3") && Contains("particle.density_kg_m3"));
  CHECK_THROWS_WITH(apply_experiment_file(p, temp_file("broken.toml", "particle = [\n")),
                    Contains("not valid TOML"));
  CHECK_THROWS_WITH(apply_experiment_file(p, "/nonexistent/exp.toml"), Contains("cannot open"));
}

TEST_CASE("the resolved parameters written as TOML read back identically", "[config]") {
  Params p;
  apply_setting(p, "release.x0_um=123.25");
  apply_setting(p, "film.critical_thickness_nm=40");
  apply_setting(p, "forces.hydrophobic=false");
  Params q;
  apply_experiment_file(q, temp_file("roundtrip.toml", params_to_toml(p)));
  CHECK(params_to_json(q) == params_to_json(p));
  CHECK(params_to_json(q)["release.x0_um"] == 123.25);
}

TEST_CASE("every key is documented with a unit-bearing name or a unitless range", "[config]") {
  auto docs = config_documentation();
  CHECK(docs.size() > 40);
  for (const auto& d : docs) {
    INFO(d.key);
    CHECK_FALSE(d.description.empty());
    CHECK_FALSE(d.range.empty());
  }
}

TEST_CASE("typed values set keys without text, exactly as the same value read from TOML", "[config]") {
  Params typed, parsed;
  const double theta = 0.1 + 55.3;  // not a short decimal: any text round trip would show
  set_key(typed, "chemistry.contact_angle_deg", theta, {"--theta-deg"});
  set_key(typed, "release.posture", std::int64_t{7}, {"--posture"});
  set_key(typed, "shape.name", std::string("irregular-b"), {"--shape"});
  set_key(typed, "forces.drag", false, {"test"});
  char text[64];
  std::snprintf(text, sizeof text, "chemistry.contact_angle_deg=%.17g", theta);
  apply_setting(parsed, text);
  apply_setting(parsed, "release.posture=7");
  apply_setting(parsed, "shape.name=irregular-b");
  apply_setting(parsed, "forces.drag=false");
  CHECK(params_to_toml(typed) == params_to_toml(parsed));
  CHECK(typed.contact_angle_rad == parsed.contact_angle_rad);
  // An integer where a number is wanted is that number; a number where an integer is wanted
  // is refused.
  set_key(typed, "particle.diameter_um", std::int64_t{80}, {"test"});
  CHECK(typed.particle_diameter_m == 80 * 1e-6);
  CHECK_THROWS_AS(set_key(typed, "release.posture", 3.5, {"--posture"}), InputError);
}

TEST_CASE("an input error carries its file, line and key as fields", "[config]") {
  Params p;
  std::string path = temp_file("fields.toml", "[particle]\n\ndensity_kg_m3 = -1\n");
  try {
    apply_experiment_file(p, path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    CHECK(e.line() == 3);
    CHECK(e.key() == "particle.density_kg_m3");
    CHECK_THAT(e.message(), Contains("outside the allowed range"));
    CHECK(std::string(e.what()) == path + ":3: particle.density_kg_m3: " + e.message());
  }
  try {
    set_key(p, "liquid.viscosity_Pa_s", -2.0, {"--set"});
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "--set");
    CHECK(e.line() == 0);
    CHECK(e.key() == "liquid.viscosity_Pa_s");
    CHECK(std::string(e.what()) == "--set liquid.viscosity_Pa_s: " + e.message());
  }
}
