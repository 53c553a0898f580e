// Scanned grains from build/make_grain (issue 15): closed, non-convex, ~10^3 hull facets,
// bit-reproducible per seed, and every bad option refused with nothing written.
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "geometry/convex_hull.hpp"
#include "bubbledem/geometry/descriptors.hpp"
#include "geometry/mesh.hpp"
#include "bubbledem/shape.hpp"
#include "geometry/grain_fixture.hpp"
#include "geometry/solids.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;
namespace geo = bubbledem::geometry;
using bubbledem::test::grain_options;
using bubbledem::test::grain_path;
using bubbledem::test::run_make_grain;

namespace {

std::string bytes_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

}  // namespace

TEST_CASE("make_grain: closed, non-convex grains with a hull of thousands of facets",
          "[geometry][grain]") {
  const auto [seed, elongation] = GENERATE(table<unsigned, double>({{1, 2.0}, {7, 1.4}, {42, 3.0}}));
  const std::string path = grain_path(seed, elongation);
  INFO(path);
  const auto mesh = geo::load_triangle_mesh(path);
  CHECK(mesh.triangles.size() == 81920);  // --triangles 81920: n = 64
  CHECK(mesh.vertices.size() == 40962);   // every STL corner copy merged back
  CHECK(geo::is_closed(mesh));
  const auto hull = geo::convex_hull(mesh.vertices, path);
  CHECK(hull.triangles.size() >= 1000);
  CHECK(hull.triangles.size() <= 10000);

  const auto d = geo::describe_mesh(path);
  CHECK(d.faces >= 80000);
  CHECK(d.closed);
  CHECK_FALSE(d.convex);
  CHECK(d.hull_volume_ratio > 1.01);  // concavities
  CHECK(d.hull_volume_ratio < 1.2);
  CHECK(d.sphericity > 0.8);
  CHECK(d.sphericity < 0.98);
  // --size-mm 0.1 is the mesh's volume-equivalent diameter; the hull's is a little more.
  CHECK(d.equivalent_diameter > 0.1);
  CHECK(d.equivalent_diameter < 0.1 * 1.07);
  // The elongation asked (L/S of the base ellipsoid) shows in the hull's proportions.
  CHECK(d.length / d.shortest == Approx(elongation).epsilon(0.25));

  const auto shape = bubbledem::resolve_shape(path, 1e-4);
  CHECK_FALSE(shape.is_sphere);
  CHECK(shape.vertices_m.size() == hull.vertices.size());
  CHECK(shape.triangles.size() == hull.triangles.size());
}

TEST_CASE("make_grain: the same seed gives the same bytes, another seed other bytes",
          "[geometry][grain]") {
  solids::TempDir dir("grain-repro");
  auto make = [&](unsigned seed, const std::string& name) {
    const std::string out = (dir.path / name).string();
    const auto r = run_make_grain(grain_options(seed, 2.0, 81920) + " --out " + out);
    INFO(r.output);
    REQUIRE(r.code == 0);
    return bytes_of(out);
  };
  const std::string a = make(11, "a.stl"), again = make(11, "again.stl"), b = make(12, "b.stl");
  CHECK(a.size() == 84 + 50 * 81920);  // binary STL: header, count, 50 bytes a triangle
  CHECK(a == again);
  CHECK(a != b);
  CHECK(a.size() == b.size());
  // Pinned: the defaults (seed 1, E 2, 81,920 triangles) give these bytes on any machine and
  // compiler (checked with GCC -O0/-O2/-O3 and clang -O2 on x86-64).
  const std::string pinned = bytes_of(grain_path(1, 2.0));
  CHECK(pinned.size() == 4096084);
  CHECK(fnv1a(pinned) == 0x88514104660cde69ull);
  // The cached fixture of the same options is the same file.
  CHECK(bytes_of(grain_path(11, 2.0)) == a);
  // --subdivisions 6 is --triangles 81920.
  const std::string out = (dir.path / "sub.stl").string();
  REQUIRE(run_make_grain("--seed 11 --subdivisions 6 --out " + out).code == 0);
  CHECK(bytes_of(out) == a);
}

TEST_CASE("make_grain: --triangles picks the smallest geodesic level with enough triangles",
          "[geometry][grain]") {
  solids::TempDir dir("grain-count");
  const std::string out = (dir.path / "g.stl").string();
  const auto r = run_make_grain("--triangles 1000 --out " + out);  // 20 * 8^2 = 1280
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("1280 triangles"));
  const auto m = geo::load_triangle_mesh(out);
  CHECK(m.triangles.size() == 1280);
  CHECK(geo::is_closed(m));
}

TEST_CASE("make_grain: bad options name the option and the range, write nothing",
          "[geometry][grain]") {
  solids::TempDir dir("grain-bad");
  const std::string out = (dir.path / "g.stl").string();
  auto refused = [&](const std::string& args, const std::string& message) {
    const auto r = run_make_grain(args);
    INFO(args << "\n" << r.output);
    CHECK(r.code != 0);
    CHECK_THAT(r.output, Contains(message));
    CHECK_FALSE(fs::exists(out));
    CHECK(fs::is_empty(dir.path));  // no temporary file left either
  };
  refused("--elongation 0.5 --out " + out, "--elongation must be a number in [1, 10]");
  refused("--elongation abc --out " + out, "--elongation must be a number in [1, 10]");
  refused("--roughness 0.9 --out " + out, "--roughness must be a number in [0, 0.5]");
  refused("--subdivisions 12 --out " + out, "--subdivisions must be an integer in [0, 9]");
  refused("--triangles 10 --out " + out, "--triangles must be an integer in [20, 5242880]");
  refused("--seed -1 --out " + out, "--seed must be an integer");
  refused("--size-mm 0 --out " + out, "--size-mm must be a number in (0, 100]");
  refused("--fracture-planes 100 --out " + out, "--fracture-planes must be an integer in [0, 64]");
  refused("--subdivisions 5 --triangles 2000 --out " + out, "exclude each other");
  refused("--colour red --out " + out, "unknown option '--colour'");
  refused("--seed 3", "--out FILE.stl is required");
  refused("--out " + (dir.path / "g.obj").string(), "--out must name a .stl file");
  refused("--out " + (dir.path / "no" / "g.stl").string(), "does not exist");
  const auto help = run_make_grain("--help");
  CHECK(help.code == 0);
  CHECK_THAT(help.output, Contains("--elongation"));
  CHECK_THAT(help.output, Contains("--size-mm"));
}
