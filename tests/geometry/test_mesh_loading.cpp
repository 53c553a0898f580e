// Mesh files: formats, bad inputs, convexity descriptors, load_mesh_shape.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/descriptors.hpp"
#include "geometry/mass_properties.hpp"
#include "bubbledem/shape.hpp"
#include "geometry/solids.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace geo = bubbledem::geometry;

namespace {

const char* kTetraObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::string ascii_stl_box() {
  const auto h = solids::hull(solids::box_points(1, 2, 3));
  std::string s = "solid box\n";
  for (const auto& t : h.triangles) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k : t) {
      char line[128];
      std::snprintf(line, sizeof line, "   vertex %.17g %.17g %.17g\n", h.vertices[k].x(),
                    h.vertices[k].y(), h.vertices[k].z());
      s += line;
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid box\n";
}

// The tetrahedron as binary PLY (float x y z; faces as "list COUNT_TYPE int"), little- or
// big-endian; `first_count` replaces the first face's count (a corrupt one, say).
std::string binary_ply_tetra(bool big_endian, const std::string& count_type = "uchar",
                             std::uint32_t first_count = 3) {
  std::string s = std::string("ply\nformat ") +
                  (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 4\nproperty list " + count_type + " int vertex_indices\nend_header\n";
  auto put = [&](const void* v, size_t n) {
    const char* b = static_cast<const char*>(v);
    for (size_t i = 0; i < n; ++i) s += b[big_endian ? n - 1 - i : i];  // the host is little-endian
  };
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& v : xyz)
    for (float c : v) put(&c, 4);
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (int f = 0; f < 4; ++f) {
    const std::uint32_t n = f == 0 ? first_count : 3;
    if (count_type == "uchar") {
      const auto c = static_cast<std::uint8_t>(n);
      put(&c, 1);
    } else {
      put(&n, 4);
    }
    for (int k : faces[f]) put(&k, 4);
  }
  return s;
}

std::string ascii_ply_tetra() {
  return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}

}  // namespace

TEST_CASE("OBJ, STL and PLY load to the same exact solids", "[geometry][load]") {
  solids::TempDir dir("formats");
  const auto obj = geo::describe_mesh(dir.file("tetra.obj", kTetraObj));
  CHECK_THAT(obj.volume, WithinRel(1.0 / 6.0, 1e-12));
  CHECK(obj.convex);
  const auto ply = geo::describe_mesh(dir.file("tetra.ply", ascii_ply_tetra()));
  CHECK_THAT(ply.volume, WithinRel(1.0 / 6.0, 1e-6));  // float coordinates
  CHECK(ply.vertices == 4);
  CHECK(ply.convex);
  // STL repeats each corner per facet: the merge by position must bring 36 back to 8.
  const auto stl = geo::describe_mesh(dir.file("box.stl", ascii_stl_box()));
  CHECK(stl.vertices == 8);
  CHECK(stl.faces == 12);
  CHECK(stl.closed);
  CHECK(stl.convex);
  CHECK_THAT(stl.volume, WithinRel(6.0, 1e-6));
  CHECK_THAT(stl.length, WithinRel(3.0, 1e-6));
  CHECK_THAT(stl.intermediate, WithinRel(2.0, 1e-6));
  CHECK_THAT(stl.shortest, WithinRel(1.0, 1e-6));
  CHECK_THAT(stl.elongation, WithinRel(2.0 / 3.0, 1e-6));
  CHECK_THAT(stl.flatness, WithinRel(0.5, 1e-6));
  CHECK_THAT(stl.circumscribed_radius, WithinRel(std::sqrt(14.0) / 2, 1e-6));
}

TEST_CASE("PLY: binary bodies load; a body that does not hold what its header declares is "
          "refused before assimp reads it", "[geometry][load]") {
  solids::TempDir dir("ply");
  for (bool big : {false, true})
    for (const char* count_type : {"uchar", "int"}) {
      const auto d = geo::describe_mesh(dir.file("tetra.ply", binary_ply_tetra(big, count_type)));
      CHECK_THAT(d.volume, WithinRel(1.0 / 6.0, 1e-6));
      CHECK(d.vertices == 4);
    }
  auto refused = [&](const std::string& name, const std::string& text, const std::string& what) {
    const std::string path = dir.file(name, text);
    INFO(name);
    CHECK_THROWS_WITH(geo::load_triangle_mesh(path), Contains(path) && Contains(what));
  };
  // A face count of 2^32 - 1 (the fuzz finding's, in binary): assimp would allocate for it.
  refused("huge_count.ply", binary_ply_tetra(false, "int", 0xffffffffu), "element 'face' row 1 of 4");
  const std::string whole = binary_ply_tetra(true);
  refused("cut.ply", whole.substr(0, whole.size() - 5), "element 'face' row 4 of 4 is cut short");
  std::string ascii = ascii_ply_tetra();
  refused("word.ply", std::string(ascii).replace(ascii.find("3 0 1 3"), 7, "3 0 x 3"), "row 2 of 4");
  refused("fraction.ply", std::string(ascii).replace(ascii.find("3 0 1 3"), 1, "2.5"), "row 2 of 4");
  refused("short.ply", ascii.substr(0, ascii.find("3 1 2 3")), "element 'face' row 4 of 4");
  refused("many.ply", std::string(ascii).replace(ascii.find("vertex 4"), 8, "vertex 999999999999"),
          "element 'vertex' row");
  refused("bare.ply", std::string(ascii).replace(ascii.find("element face"), 0, "element x 5\n"),
          "element 'x' has rows but no properties");
  refused("noformat.ply", "ply\nelement vertex 0\nend_header\n", "without a format line");
}

TEST_CASE("L-shaped prism is non-convex with hull volume ratio 7/6", "[geometry][load]") {
  const auto d = geo::describe_mesh(solids::source_path("tests/data/l_prism.obj"));
  CHECK(d.closed);
  CHECK_FALSE(d.convex);
  CHECK_THAT(d.hull_volume_ratio, WithinRel(7.0 / 6.0, 1e-12));
  CHECK_THAT(d.volume, WithinRel(3.5, 1e-12));  // the hull's
  CHECK(d.vertices == 12);
  CHECK(d.faces == 20);
}

TEST_CASE("an open mesh is reported as open, not convex", "[geometry][load]") {
  solids::TempDir dir("open");
  // The tetrahedron without its last face.
  const auto d = geo::describe_mesh(
      dir.file("open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n"));
  CHECK_FALSE(d.closed);
  CHECK_FALSE(d.convex);
  CHECK(std::isnan(d.hull_volume_ratio));
  CHECK_THAT(d.volume, WithinRel(1.0 / 6.0, 1e-12));
}

TEST_CASE("bad meshes give InputError naming the file", "[geometry][load]") {
  solids::TempDir dir("bad");
  auto fails = [](const std::string& path, const std::string& what) {
    try {
      geo::load_triangle_mesh(path);
      bubbledem::load_mesh_shape(path, 1e-4);
      FAIL("no InputError for " << path);
    } catch (const bubbledem::InputError& e) {
      CHECK_THAT(e.what(), Contains(path));
      CHECK_THAT(e.what(), Contains(what));
    }
  };
  fails((dir.path / "missing.obj").string(), "does not exist");
  fails(dir.file("empty.obj", ""), "empty");
  fails(dir.file("text.stl", "this is not a mesh, just words\n"), "");
  fails(dir.file("junk.obj", "hello world\nthis is not a mesh\n"), "");
  fails(dir.file("flat.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"), "coplanar");
  fails(dir.file("nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"),
        "non-finite");
  fails(dir.file("inf.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 inf\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"),
        "non-finite");
  fails(dir.file("three.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "four non-coplanar");
}

TEST_CASE("load_mesh_shape: principal frame, equivalent diameter, Shape fields", "[geometry][load]") {
  const double d = 1e-4;
  const auto s = bubbledem::load_mesh_shape(solids::source_path("tests/data/l_prism.obj"), d);
  CHECK(s.name == "l_prism");
  CHECK_FALSE(s.is_sphere);
  CHECK_THAT(s.volume_m3, WithinRel(std::numbers::pi * d * d * d / 6, 1e-12));
  CHECK_THAT(s.equivalent_radius_m, WithinRel(d / 2, 1e-15));
  geo::TriangleMesh m{s.vertices_m, s.triangles, {}};
  const auto mp = geo::mass_properties(m);
  CHECK(mp.centroid.norm() < 1e-12 * d);
  CHECK(std::abs(mp.inertia(0, 1)) + std::abs(mp.inertia(0, 2)) + std::abs(mp.inertia(1, 2)) <
        1e-10 * mp.inertia.trace());
  CHECK((mp.inertia.diagonal() / mp.volume - s.inertia_per_mass_m2).norm() < 1e-12 * d * d);
  CHECK(s.inertia_per_mass_m2[0] <= s.inertia_per_mass_m2[1]);
  CHECK(s.inertia_per_mass_m2[1] <= s.inertia_per_mass_m2[2]);
  CHECK_THAT(s.area_m2, WithinRel(geo::surface_area(m), 1e-12));
  CHECK(geo::is_closed(m));
}

TEST_CASE("a mesh loaded again is the same shape; a file rewritten under its name is read again",
          "[geometry][load]") {
  solids::TempDir dir("reload");
  const std::string path = dir.file("grain.obj", kTetraObj);
  const auto first = bubbledem::load_mesh_shape(path, 1e-4);  // read by assimp, hull by Qhull
  const auto again = bubbledem::load_mesh_shape(path, 1e-4);  // the kept hull
  CHECK(again.vertices_m == first.vertices_m);
  CHECK(again.triangles == first.triangles);
  CHECK(again.inertia_per_mass_m2 == first.inertia_per_mass_m2);
  CHECK(again.area_m2 == first.area_m2);
  const auto bigger = bubbledem::load_mesh_shape(path, 2e-4);
  CHECK_THAT(bigger.volume_m3, WithinRel(std::numbers::pi * 8e-12 / 6, 1e-12));
  // The same name and byte count, another solid (stretched along x): never the kept hull.
  std::string stretched = kTetraObj;
  stretched.replace(stretched.find("v 1 0 0"), 7, "v 3 0 0");
  dir.file("grain.obj", stretched);
  const auto rewritten = bubbledem::load_mesh_shape(path, 1e-4);
  CHECK_THAT(rewritten.volume_m3, WithinRel(first.volume_m3, 1e-12));
  CHECK(rewritten.circumscribed_radius_m > 1.2 * first.circumscribed_radius_m);
  CHECK_THAT(bubbledem::load_mesh_shape(path, 1e-4).circumscribed_radius_m,
             WithinRel(rewritten.circumscribed_radius_m, 1e-15));
}

TEST_CASE("make_sphere is analytic", "[geometry][shape]") {
  const auto s = bubbledem::make_sphere(1e-4);
  CHECK(s.is_sphere);
  CHECK(s.vertices_m.empty());
  CHECK_THAT(s.equivalent_radius_m, WithinRel(5e-5, 1e-15));
  CHECK_THAT(s.circumscribed_radius_m, WithinRel(5e-5, 1e-15));
  CHECK_THAT(s.inertia_per_mass_m2[2], WithinRel(0.4 * 25e-10, 1e-15));
  CHECK_THAT(s.area_m2, WithinRel(4 * std::numbers::pi * 25e-10, 1e-15));
  CHECK_THAT(s.sphericity(), WithinRel(1.0, 1e-12));
  CHECK_THROWS_AS(bubbledem::make_sphere(-1), bubbledem::InputError);
}

// A ~1M-triangle tessellated sphere: every one of its 499,002 vertices is on its hull. Its load
// time is printed, not bounded (speed figures belong in a benchmark: docs/shapes.md).
TEST_CASE("a million-triangle convex mesh loads with every vertex on its hull", "[geometry][load][large]") {
  solids::TempDir dir("big");
  const int nu = 1000, nv = 500;  // 2 * nu * (nv - 1) = 998000 triangles
  std::string text;
  text.reserve(60u * nu * nv);
  char line[96];
  for (int j = 1; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const double th = std::numbers::pi * j / nv, ph = 2 * std::numbers::pi * i / nu;
      std::snprintf(line, sizeof line, "v %.9f %.9f %.9f\n", std::sin(th) * std::cos(ph),
                    std::sin(th) * std::sin(ph), std::cos(th));
      text += line;
    }
  text += "v 0 0 1\nv 0 0 -1\n";
  const int north = nu * (nv - 1) + 1, south = north + 1;
  auto id = [&](int j, int i) { return (j - 1) * nu + (i % nu) + 1; };
  for (int i = 0; i < nu; ++i) {
    text += "f " + std::to_string(north) + " " + std::to_string(id(1, i)) + " " + std::to_string(id(1, i + 1)) + "\n";
    text += "f " + std::to_string(south) + " " + std::to_string(id(nv - 1, i + 1)) + " " + std::to_string(id(nv - 1, i)) + "\n";
  }
  for (int j = 1; j + 1 < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      text += "f " + std::to_string(id(j, i)) + " " + std::to_string(id(j + 1, i)) + " " + std::to_string(id(j + 1, i + 1)) + "\n";
      text += "f " + std::to_string(id(j, i)) + " " + std::to_string(id(j + 1, i + 1)) + " " + std::to_string(id(j, i + 1)) + "\n";
    }
  const auto path = dir.file("big.obj", text);
  const auto t0 = std::chrono::steady_clock::now();
  const auto d = geo::describe_mesh(path);
  const auto s = bubbledem::load_mesh_shape(path, 1e-4);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("describe_mesh + load_mesh_shape of " << d.faces << " triangles: " << secs << " s");
  CHECK(d.faces == 2 * nu * (nv - 1));
  CHECK(d.closed);
  CHECK(d.convex);
  CHECK_THAT(d.sphericity, WithinAbs(1.0, 1e-4));
  CHECK(s.vertices_m.size() == size_t(d.vertices));
}
