// The six shipped irregular particles (docs/model.md section 7) and shape resolution.
#include <catch2/catch.hpp>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/descriptors.hpp"
#include "bubbledem/geometry/shape_library.hpp"
#include "bubbledem/shape.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace geo = bubbledem::geometry;

TEST_CASE("irregular-a..f have the paper's sphericities, in order", "[geometry][shipped]") {
  const std::vector<std::pair<std::string, double>> table = {
      {"irregular-a", 0.856}, {"irregular-b", 0.833}, {"irregular-c", 0.826},
      {"irregular-d", 0.799}, {"irregular-e", 0.798}, {"irregular-f", 0.746}};
  double previous = 1;
  for (const auto& [name, psi] : table) {
    INFO(name);
    const std::string path = geo::shipped_shape_path(name);
    REQUIRE_FALSE(path.empty());
    const auto d = geo::describe_mesh(path);
    CHECK_THAT(d.sphericity, WithinAbs(psi, 0.002));
    CHECK(d.sphericity < previous);
    previous = d.sphericity;
    CHECK(d.closed);
    CHECK(d.convex);
    CHECK_THAT(d.equivalent_diameter, WithinRel(100.0, 1e-5));  // written at 100 um
    const auto s = bubbledem::resolve_shape(name, 1e-4);
    CHECK_THAT(s.sphericity(), WithinAbs(psi, 0.002));
    CHECK_THAT(s.volume_m3, WithinRel(std::numbers::pi * 1e-12 / 6, 1e-12));
    CHECK(s.circumscribed_radius_m > s.equivalent_radius_m);
  }
}

TEST_CASE("the six particles differ in habit, not only in scale", "[geometry][shipped]") {
  std::vector<geo::ShapeDescriptors> ds;
  for (char c = 'a'; c <= 'f'; ++c) ds.push_back(geo::describe_mesh(geo::shipped_shape_path(std::string("irregular-") + c)));
  for (size_t i = 0; i < ds.size(); ++i)
    for (size_t j = i + 1; j < ds.size(); ++j)
      CHECK(std::abs(ds[i].elongation - ds[j].elongation) + std::abs(ds[i].flatness - ds[j].flatness) > 0.03);
}

TEST_CASE("resolve_shape: sphere, shipped names, paths, unknown names", "[geometry][shape]") {
  CHECK(bubbledem::resolve_shape("sphere", 1e-4).is_sphere);
  const auto cube = bubbledem::resolve_shape(geo::asset_dir() + "/cube.obj", 1e-4);
  CHECK(cube.name == "cube");
  CHECK_THAT(cube.sphericity(), WithinAbs(0.806, 5e-4));
  try {
    bubbledem::resolve_shape("irregular-z", 1e-4);
    FAIL("no InputError");
  } catch (const bubbledem::InputError& e) {
    CHECK_THAT(e.what(), Contains("irregular-z"));
    CHECK_THAT(e.what(), Contains("irregular-a"));
    CHECK_THAT(e.what(), Contains("irregular-f"));
  }
}
