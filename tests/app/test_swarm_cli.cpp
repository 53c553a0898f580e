// `bubbledem swarm` as a user runs it: the files, a rerun from the written experiment.toml
// giving the same swarm, and every bad input refused with a message naming it, exit 2,
// nothing written.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_checks.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
using cli_test::Run;
using cli_test::run_cli;

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("bubbledem_swarm_", name); }

fs::path write_experiment(const std::string& name, const std::string& text) {
  const fs::path dir = fresh_dir(name + "_in");
  fs::create_directories(dir);
  std::ofstream(dir / "swarm.toml") << text;
  return dir / "swarm.toml";
}

// Two particles that land on the bubble's top side by side, for 0.1 s.
const char* kTwo = R"([run]
max_time_s = 0.1
[swarm]
count = 2
positions_um = [[-60, 0, 700], [60, 0, 700]]
sample_interval_s = 0.01
)";

nlohmann::json without_wall_times(nlohmann::json j) {
  j.erase("cost");
  for (auto& p : j["particles"]) p.erase("wall_time_s");
  return j;
}

void expect_refused(const std::string& toml, const std::string& extra, const std::string& message) {
  INFO(toml);
  cli_test::expect_refused("swarm " + write_experiment("bad", toml).string() + " " + extra, {message});
}
}  // namespace

TEST_CASE("swarm writes its files and its experiment.toml repeats the run", "[swarm][cli]") {
  const fs::path in = write_experiment("ok", std::string(kTwo) + "release = \"cloud\"\n");
  const fs::path out = fresh_dir("ok_out"), again = fresh_dir("ok_again");
  Run r = run_cli("swarm " + in.string() + " --set swarm.friction_coefficient=0.5 --vtk --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("swarm of 2"));
  for (const char* f : {"swarm.json", "series.csv", "trajectories.csv", "experiment.toml", "vtk/swarm.pvd"})
    CHECK(fs::exists(out / f));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "swarm.json"));
  CHECK(j["count"] == 2);
  CHECK(j["swarm"]["pair"]["friction_coefficient"] == 0.5);
  Run r2 = run_cli("swarm " + (out / "experiment.toml").string() + " --out " + again.string());
  INFO(r2.output);
  REQUIRE(r2.code == 0);
  const nlohmann::json j2 = nlohmann::json::parse(std::ifstream(again / "swarm.json"));
  CHECK(without_wall_times(j2) == without_wall_times(j));
}

TEST_CASE("swarm refuses bad input before anything is written", "[swarm][cli]") {
  expect_refused("[run]\nmax_time_s = 1\n", "", "needs a [swarm] table");
  expect_refused("[swarm]\ncount = 0\n", "", "swarm.count");
  expect_refused("[swarm]\ncount = 2.5\n", "", "whole number");
  expect_refused("[swarm]\ncount = 2\ncolour = 3\n", "", "unknown key 'swarm.colour'");
  expect_refused(kTwo, "--set swarm.restitution=1.5", "swarm.restitution");
  expect_refused(kTwo, "--set swarm.tangential_spring=1", "swarm.tangential_spring");
  expect_refused(kTwo, "--set swarm.tangential_stiffness_ratio=0", "swarm.tangential_stiffness_ratio");
  expect_refused(kTwo, "--set swarm.positions_um=[[0,0,700],[10,0,700]]", "particles 0 and 1 overlap");
  expect_refused(kTwo, "--set swarm.count=3", "2 positions for count = 3");
  expect_refused("[swarm]\ncount = 5000\ncloud_radius_um = 100\ncloud_height_um = 100\n", "",
                 "cannot hold 5000 particles");
  expect_refused("[swarm]\ncount = 2\ncloud_radius_um = 1e5\n", "", "larger than the domain");
  expect_refused("[swarm]\ncount = 2\nshapes = [\"no-such-shape\"]\n", "", "no-such-shape");
  expect_refused("[particle]\ndiameter_um = -1\n[swarm]\ncount = 2\n", "", "particle.diameter_um");
}
