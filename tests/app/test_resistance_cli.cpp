// `bubbledem resistance` as a user runs it: the JSON and CSV it writes (SI matrices beside the
// bubble and in free space, the dimensionless functions), --plane and the mobile plane, --help,
// and every input it cannot answer exactly refused with nothing written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "cli_checks.hpp"
#include "cli_runner.hpp"

using Catch::Detail::Approx;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
using cli_test::Run;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("resistance writes the sphere's 6x6 matrices beside the bubble and in free space", "[resistance][cli]") {
  const fs::path out = cli_test::fresh_dir("bubbledem_resistance_", "ok");
  const Run r = cli_test::run_cli("resistance sphere --gap-um 50 1 0.05 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("R_b = 500 um"));
  const nlohmann::json j = read_json(out / "resistance.json");
  REQUIRE(j["gaps"].size() == 3);
  CHECK(j["diameter_um"] == 100.0);
  CHECK(j["bubble_radius_um"] == 500.0);
  const double a = 50e-6, mu = 1e-3, pi = std::numbers::pi;
  CHECK(j["free_space"][0][0].get<double>() == Approx(6 * pi * mu * a));
  CHECK(j["free_space"][3][3].get<double>() == Approx(8 * pi * mu * a * a * a));
  for (const auto& g : j["gaps"]) {
    const auto& m = g["matrix"];
    CHECK(m[2][2].get<double>() == Approx(6 * pi * mu * a * g["xa"].get<double>()));  // n = +z
    CHECK(m[0][0].get<double>() == Approx(6 * pi * mu * a * g["ya"].get<double>()));
    CHECK(m[5][5].get<double>() == Approx(8 * pi * mu * a * a * a * g["xc"].get<double>()));
    CHECK(m[0][4].get<double>() == Approx(m[4][0].get<double>()));  // reciprocity
    CHECK(g["xa"].get<double>() > g["ya"].get<double>());
    CHECK(g["series_bound"].get<double>() < 1e-3);
  }
  CHECK(j["gaps"][2]["gap_over_radius"].get<double>() == Approx(0.001));
  const std::string csv = read_text(out / "resistance.csv");
  CHECK_THAT(csv, Contains("gap_um,gap_over_radius,xa,ya,yb,xc,yc\n50,1,"));
}

TEST_CASE("resistance --plane gives Brenner's head-on values and the mobile plane on request", "[resistance][cli]") {
  const fs::path out = cli_test::fresh_dir("bubbledem_resistance_", "plane");
  const Run r = cli_test::run_cli("resistance sphere --plane --json --gap-um 50 15 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j["bubble"] == "plane (R_b -> infinity)");
  CHECK(j["gaps"][0]["xa"].get<double>() == Approx(2.1255).epsilon(1e-4));  // Brenner, h/R = 1
  CHECK(j["gaps"][1]["xa"].get<double>() == Approx(4.6107).epsilon(1e-4));  // h/R = 0.3
  const fs::path out2 = cli_test::fresh_dir("bubbledem_resistance_", "mobile");
  const Run m = cli_test::run_cli("resistance sphere --plane --set 'bubble.surface=\"mobile\"' --json --gap-um 50 --out " +
                        out2.string());
  INFO(m.output);
  REQUIRE(m.code == 0);
  const nlohmann::json jm = nlohmann::json::parse(m.output);
  CHECK(jm["bubble_surface"] == "mobile");
  CHECK(jm["gaps"][0]["xa"].get<double>() == Approx(1.5967).epsilon(1e-4));  // Brenner's free surface
}

TEST_CASE("resistance refuses a non-sphere, a finite mobile bubble and bad gaps, writing nothing", "[resistance][cli]") {
  cli_test::expect_refused("resistance irregular-a --gap-um 1",
                           {"irregular-a", "image system of a sphere", "not built", "--plane"});
  cli_test::expect_refused("resistance sphere --set 'bubble.surface=\"mobile\"' --gap-um 1",
                           {"mobile", "--plane"});
  cli_test::expect_refused("resistance sphere --gap-um 0", {"--gap-um"}, 105);
  cli_test::expect_refused("resistance sphere --gap-um -3", {"--gap-um"}, 105);
  cli_test::expect_refused("resistance sphere", {"--gap-um"}, 106);
  cli_test::expect_refused("resistance sphere --gap-um 1e-9", {"below 1e-9"});
  cli_test::expect_refused("resistance sphere --set bubble.radius_um=5000 --gap-um 0.05",
                           {"not converged", "O'Neill & Majumdar"}, 3);
  cli_test::expect_refused("resistance sphere --set particle.diameter_um=-1 --gap-um 1", {"particle.diameter_um"});
}

TEST_CASE("resistance of a cube beside the plane and in free space by the Stokeslet solver", "[resistance][cli]") {
  const fs::path out = cli_test::fresh_dir("bubbledem_resistance_", "cube");
  const Run r = cli_test::run_cli("resistance cube --plane --points 60 --posture 3 --gap-um 50 15 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("regularized Stokeslets; free space (N = "));
  const nlohmann::json j = read_json(out / "resistance.json");
  CHECK(j["shape"] == "cube");
  CHECK(j["solver"]["points_setting"] == 60);
  CHECK(j["orientation_quat"].size() == 4);
  const auto& free = j["free_space"];
  const double a = 50e-6, mu = 1e-3, pi = std::numbers::pi;
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) CHECK(free[i][k].get<double>() == Approx(free[k][i].get<double>()).margin(1e-12 * free[0][0].get<double>()));
  // Hubbard & Douglas: R_h = 0.662 of the side, 1.067 a; coarse here (N ~ 200): within 5 %.
  CHECK(free[0][0].get<double>() / (6 * pi * mu * a) == Approx(1.067).epsilon(0.05));
  REQUIRE(j["gaps"].size() == 2);
  for (const auto& g : j["gaps"]) {
    CHECK(g["points"].get<int>() > 0);
    CHECK(g["xa"].get<double>() > g["ya"].get<double>());
    CHECK(g["matrix"][2][2].get<double>() > free[2][2].get<double>());  // the wall resists
  }
  CHECK(j["gaps"][1]["xa"].get<double>() > j["gaps"][0]["xa"].get<double>());
  CHECK_THAT(read_text(out / "resistance.csv"), Contains("gap_um,gap_over_radius,xa,ya,yb,xc,yc\n50,1,"));
}

TEST_CASE("resistance --stokeslets gives the sphere by the solver, near Brenner's series", "[resistance][cli]") {
  const fs::path out = cli_test::fresh_dir("bubbledem_resistance_", "stokeslets");
  const Run r = cli_test::run_cli("resistance sphere --plane --stokeslets --points 250 --json --gap-um 50 --out " +
                                  out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.output);
  CHECK(j["gaps"][0]["xa"].get<double>() == Approx(2.1255).epsilon(0.02));  // Brenner, h/R = 1
  CHECK(j["gaps"][0]["ya"].get<double>() == Approx(1.3828).epsilon(0.02));  // O'Neill
  CHECK_THAT(j["gaps"][0]["method"].get<std::string>(), Contains("regularized Stokeslets"));
}

TEST_CASE("resistance refuses what the Stokeslet solver does not have, writing nothing", "[resistance][cli]") {
  cli_test::expect_refused("resistance cube --gap-um 5", {"cube", "image system of a sphere", "--plane"});
  cli_test::expect_refused("resistance sphere --stokeslets --gap-um 5", {"image system of a sphere", "--plane"});
  cli_test::expect_refused("resistance cube --plane --set 'bubble.surface=\"mobile\"' --gap-um 5",
                           {"cube", "mobile", "shear-free plane is not built"});
  cli_test::expect_refused("resistance cube --plane --gap-um 0.01", {"--gap-um 0.01", "max_points = 4000"});
  cli_test::expect_refused("resistance cube --plane --points 5 --gap-um 1", {"--points"}, 105);
  cli_test::expect_refused("resistance nosuch.obj --plane --gap-um 1", {"nosuch.obj"});
}

TEST_CASE("resistance --help names the functions, the sources and the units", "[resistance][cli]") {
  const Run r = cli_test::run_cli("resistance --help");
  REQUIRE(r.code == 0);
  for (const char* w : {"Brenner 1961", "O'Neill 1964", "Jeffrey & Onishi 1984", "N s/m", "--gap-um", "--plane",
                        "regularized Stokeslets", "--points", "--stokeslets"})
    CHECK_THAT(r.output, Contains(w));
}
