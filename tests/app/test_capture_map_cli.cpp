// `bubbledem capture-map` as a user runs it: both files, and every bad input rejected with a
// clear message, a non-zero exit and nothing written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "bubbledem/render/image.hpp"
#include "cli_runner.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
using cli_test::Run;
using cli_test::run_cli;

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("bubbledem_map_", name); }

// Coarse enough to take about a second: 4 rays, 40 um scan, 4 um edges.
const std::string kCoarse = " --azimuths 4 --set critical.tolerance_um=4 --set critical.scan_step_um=40";

void expect_rejected(const std::string& args, const std::string& message) {
  fs::path out = fresh_dir("rejected");
  Run r = run_cli("capture-map " + args + " --out " + out.string());
  INFO(args << "\n" << r.output);
  CHECK(r.code != 0);
  CHECK_THAT(r.output, Contains(message));
  CHECK_FALSE(fs::exists(out));
}
}  // namespace

TEST_CASE("capture-map writes the map as JSON and PNG", "[capture_map][cli]") {
  fs::path out = fresh_dir("ok");
  Run r = run_cli("capture-map --theta-deg 55.4" + kCoarse + " --jobs 2 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("capture map: 4/4 rays"));  // progress on stderr
  nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "capture_map.json"));
  for (const char* key : {"grid", "rays", "captured_area_fraction", "paper_critical_offset_um",
                          "paper_capture_probability", "parameters"})
    CHECK(j.contains(key));
  REQUIRE(j["rays"].size() == 4);
  const auto& point = j["rays"][1]["points"][0];
  for (const char* key : {"x_um", "y_um", "captured", "collision_angle_deg", "induction_time_ms"})
    CHECK(point.contains(key));
  CHECK(j["rays"][1]["azimuth_deg"].get<double>() == Approx(90));
  bubbledem::render::Image img = bubbledem::render::read_png((out / "capture_map.png").string());
  CHECK(img.width > 600);
  CHECK(img.height > 600);
}

TEST_CASE("capture-map rejects bad input and leaves no output", "[capture_map][cli]") {
  expect_rejected("--posture 12", "[0, 11]");
  expect_rejected("--azimuths 0", "--azimuths");
  expect_rejected("--set critical.scan_step_um=0", "critical.scan_step_um = 0");
  expect_rejected("--set critical.scan_step_um=-5", "critical.scan_step_um");
  expect_rejected("--set release.y0_um=10", "release.y0_um must be 0");
  expect_rejected("--shape irregular-z", "irregular-z");
  expect_rejected("--x0-um 10", "--x0-um: capture-map sets the release point itself");
  expect_rejected("--set run.max_time_s=0.02" + kCoarse, "never reached the bubble");
  Run help = run_cli("capture-map --help");
  CHECK(help.code == 0);
  CHECK_THAT(help.output, Contains("--azimuths") && Contains("um"));
}
