// The large-mesh case of issue 15: a scanned grain of 10^6 triangles loads, hulls and
// simulates one trajectory in bounded time and memory (figures: docs/shapes.md,
// "Scanned grains").
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bubbledem/geometry/descriptors.hpp"
#include "bubbledem/shape.hpp"
#include "cli_runner.hpp"
#include "geometry/grain_fixture.hpp"

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double max_child_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return double(u.ru_maxrss) / 1024;  // kilobytes on Linux
}

}  // namespace

TEST_CASE("a million-triangle scanned grain loads and hulls in seconds", "[geometry][grain][large]") {
  const std::string path = bubbledem::test::grain_path(3, 2.0, 1000000);
  const auto t0 = std::chrono::steady_clock::now();
  const auto d = bubbledem::geometry::describe_mesh(path);
  const double describe_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const auto s = bubbledem::load_mesh_shape(path, 1e-4);
  const double load_s = seconds_since(t1);
  WARN("describe_mesh " << describe_s << " s, load_mesh_shape " << load_s << " s; hull "
                        << s.vertices_m.size() << " vertices, " << s.triangles.size() << " facets");
  CHECK(d.faces == 1003520);  // 20 * 224^2
  CHECK(d.vertices == 501762);
  CHECK(d.closed);
  CHECK_FALSE(d.convex);
  CHECK(d.hull_volume_ratio > 1.01);
  CHECK(s.triangles.size() >= 1000);
  CHECK(s.triangles.size() <= 20000);
  CHECK(load_s < 180);  // a bound against a hang, not a speed goal (docs/shapes.md has the figures)
}

TEST_CASE("a million-triangle scanned grain simulates one trajectory under the default film model",
          "[geometry][grain][large]") {
  const std::string path = bubbledem::test::grain_path(3, 2.0, 1000000);
  const fs::path out = cli_test::fresh_dir("bubbledem_large_grain_", "run");
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = cli_test::run_cli("simulate --shape " + path + " --x0-um 200 --out " + out.string());
  const double wall_s = seconds_since(t0);
  const double rss_mb = max_child_rss_mb();
  INFO(r.output);
  REQUIRE(r.code == 0);
  WARN("simulate of a 1,003,520-triangle grain: " << wall_s << " s wall, max RSS of a child "
                                                  << rss_mb << " MB");
  const auto s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  CHECK(s["parameters"]["film.model"] == "paper");  // the default
  // Released 200 um off axis, well inside the critical offset of a near-spherical grain.
  CHECK(s["captured"] == true);
  CHECK(s["end_reason"] == "rest");
  CHECK(s["collision_angle_deg"].get<double>() > 5);
  CHECK(s["collision_angle_deg"].get<double>() < 60);
  CHECK(s["steps"].get<long>() > 1000);
  CHECK(wall_s < 120);
  CHECK(rss_mb < 1024);
  fs::remove_all(out);
}
