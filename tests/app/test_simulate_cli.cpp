// The `simulate` and `config` commands as a user runs them: outputs, and every bad input
// rejected with a clear message, a non-zero exit and nothing written.
#include <catch2/catch.hpp>

#include "cli_runner.hpp"
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
using cli_test::Run;
using cli_test::run_cli;

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("bubbledem_cli_", name); }

void expect_rejected(const std::string& args, const std::string& message) {
  fs::path out = fresh_dir("rejected");
  Run r = run_cli("simulate " + args + " --out " + out.string());
  INFO(args << "\n" << r.output);
  CHECK(r.code != 0);
  CHECK_THAT(r.output, Contains(message));
  CHECK_FALSE(fs::exists(out));
}
}  // namespace

TEST_CASE("simulate writes the trajectory, the summary and a repeatable experiment", "[cli]") {
  fs::path out = fresh_dir("ok");
  Run r = run_cli("simulate --x0-um 200 --set run.stop_at=D --out " + out.string());
  REQUIRE(r.code == 0);
  std::ifstream csv(out / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"t_s", "x_m", "speed_mm_s", "qw", "h_m", "alpha_deg", "stage",
                             "F_lubrication_N", "F_capillary_N"})
    CHECK_THAT(header, Contains(column));
  nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  for (const char* key : {"captured", "collision_angle_deg", "speed_at_collision_mm_s",
                          "terminal_velocity_mm_s", "induction_time_ms", "t_B_s", "t_C_s", "t_D_s",
                          "t_E_s", "steps", "wall_time_s", "parameters"})
    CHECK(s.contains(key));
  CHECK(s["captured"] == true);
  CHECK(s["parameters"]["release.x0_um"] == 200.0);

  // The written experiment repeats the run exactly.
  fs::path again = fresh_dir("again");
  REQUIRE(run_cli("simulate " + (out / "experiment.toml").string() + " --out " + again.string())
              .code == 0);
  nlohmann::json s2 = nlohmann::json::parse(std::ifstream(again / "summary.json"));
  CHECK(s2["collision_angle_deg"] == s["collision_angle_deg"]);
  CHECK(s2["t_D_s"] == s["t_D_s"]);
  CHECK(s2["parameters"] == s["parameters"]);
}

TEST_CASE("simulate rejects bad input and leaves no output", "[cli]") {
  expect_rejected("--set particle.diamter_um=80", "did you mean 'particle.diameter_um'");
  expect_rejected("--set liquid.viscosity_Pa_s=-1", "liquid.viscosity_Pa_s");
  expect_rejected("--theta-deg nan", "finite");
  expect_rejected("--theta-deg 190", "(0, 180)");
  expect_rejected("--theta-deg 70", "not a row of Table 2");
  expect_rejected("--shape /nonexistent/particle.obj", "/nonexistent/particle.obj");
  expect_rejected("--shape irregular-z", "irregular-z");
  expect_rejected("/nonexistent/experiment.toml", "/nonexistent/experiment.toml");
  expect_rejected("--posture 12", "[0, 11]");
  fs::path empty = fs::temp_directory_path() / "bubbledem_cli_empty.obj";
  std::ofstream(empty).close();
  expect_rejected("--shape " + empty.string(), empty.string());
}

// A Hamaker constant of 1e300 J: the first step's speed is ~1e291 m/s (finite, a runaway).
// The run ends as "numerical" with its last good state (the release), exit status 3.
TEST_CASE("a runaway state stops the run naming the time and step", "[cli]") {
  fs::path out = fresh_dir("runaway");
  Run r = run_cli("simulate --set chemistry.hamaker_J=1e300 --out " + out.string());
  INFO(r.output);
  CHECK(r.code == 3);
  CHECK_THAT(r.output, Contains("after step 0 (t = 0 s, the last good state): runaway"));
  nlohmann::json s = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  CHECK(s["end_reason"] == "numerical");
  CHECK(s["steps"] == 0);
  fs::remove_all(out);
}

TEST_CASE("config --defaults lists every key with unit and range", "[cli]") {
  Run r = run_cli("config --defaults");
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Contains("particle.diameter_um") && Contains("forces.capillary") &&
                           Contains("numerics.fixed_dt_s") && Contains("1e-07"));
  Run help = run_cli("simulate --help");
  CHECK(help.code == 0);
  CHECK_THAT(help.output, Contains("--x0-um"));
}
