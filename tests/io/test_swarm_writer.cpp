// The swarm's files (io/swarm_writer.hpp) from a SwarmResult built by hand: swarm.json holds
// simulate's summary per particle, trajectories.csv simulate's columns, experiment.toml a
// [swarm] table that reads back, and the VTK series a Piece per particle present.
#include <toml++/toml.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "cli_runner.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/io/run_writer.hpp"
#include "bubbledem/io/swarm_writer.hpp"

using namespace bubbledem;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = cli_test::fresh_dir("bubbledem_swarm_io_", name);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

Sample sample(double t, double z, bool attached) {
  Sample s;
  s.t_s = t;
  s.x = {1e-5 * t, 0, z};
  s.v = {0, 0, -0.01};
  s.omega = {0, 0.5, 0};
  s.q = Eigen::Quaterniond(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()));
  s.h_m = z - 550e-6;
  s.attached = attached;
  s.stage = attached ? 5 : 1;
  return s;
}

Shape tetrahedron() {
  Shape s;
  s.name = "tetra";
  s.equivalent_radius_m = 40e-6;
  s.vertices_m = {{40e-6, 0, 0}, {0, 40e-6, 0}, {0, 0, 40e-6}, {-20e-6, -20e-6, -20e-6}};
  s.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return s;
}

// Three particles sampled every millisecond: 0 runs to 3 ms (an event row at 1.5 ms, attached
// at the end), 1 passes the bubble at 2.4 ms, 2 (a tetrahedron) runs to 3 ms.
SwarmResult small_swarm() {
  SwarmResult r;
  r.settings.count = 3;
  r.settings.seed = 42;
  r.settings.positions_m = {{0, 0, 1.5e-3}, {1e-4, 0, 1.6e-3}, {0, -2e-4, 1.7e-3}};
  r.settings.cloud_radius_m = 0.6e-3;
  r.settings.cloud_height_m = 0.3e-3;
  r.settings.shapes = {"sphere", "sphere", "tetra"};
  r.settings.diameters_m = {100e-6, 80e-6};
  r.settings.densities_kg_m3 = {2650};
  r.settings.diameter_min_m = 50e-6;
  r.settings.diameter_max_m = 150e-6;
  r.settings.pair.contact = PairContactModel::hertz;
  r.settings.pair.lubrication = false;
  r.settings.pair.lubrication_min_gap_m = 20e-9;
  r.settings.sample_interval_s = 1e-3;
  const Shape shapes[] = {make_sphere(100e-6), make_sphere(80e-6), tetrahedron()};
  const double ends[] = {3e-3, 2.4e-3, 3e-3};
  for (int id = 0; id < 3; ++id) {
    SwarmParticle p;
    p.id = id;
    p.shape = shapes[id];
    p.detachments = id == 0 ? 1 : 0;
    TrajectoryResult& t = p.result;
    t.params = r.base;
    t.shape_name = p.shape.name;
    t.equivalent_radius_m = p.shape.equivalent_radius_m;
    for (double s : {0.0, 1e-3, 2e-3}) t.samples.push_back(sample(s, 1.5e-3 - s / 10, false));
    if (id == 0) t.samples.insert(t.samples.begin() + 2, sample(1.5e-3, 1.4e-3, false));
    if (id == 0) t.events.B = t.samples[2];
    t.samples.push_back(sample(ends[id], 1.2e-3, id == 0));
    t.events.end = t.samples.back();
    t.captured = id == 0;
    t.end_reason = id == 1 ? EndReason::passed : EndReason::time_limit;
    t.steps = 100 + id;
    r.particles.push_back(p);
  }
  const double times[] = {0, 1e-3, 2e-3, 3e-3};
  for (int k = 0; k <= 3; ++k)
    r.series.push_back({times[k], k == 3 ? 1 : 0, k == 3 ? 1 / 3.0 : 0, k == 3 ? 0.004 : 0,
                        k >= 2 ? 1 : 0, k == 3 ? 2 : 3, k, k / 2});
  r.steps = 300;
  r.particle_steps = 800;
  r.pair_checks = 55;
  r.wall_time_s = 0.4;
  r.max_overlap_fraction = 0.01;
  return r;
}

void no_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp") == std::string::npos);
}

}  // namespace

TEST_CASE("write_swarm: swarm.json is simulate's summary per particle, the series, the cost",
          "[swarm_io]") {
  const SwarmResult r = small_swarm();
  const fs::path out = fresh_dir("json");
  io::write_swarm(r, out.string());
  const nlohmann::json j = nlohmann::json::parse(slurp(out / "swarm.json"));
  REQUIRE(j["particles"].size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    nlohmann::json expected = io::trajectory_summary(r.particles[i].result);
    expected["id"] = i;
    expected["detachments"] = r.particles[i].detachments;
    expected["residual_force_N"] = r.particles[i].residual_force_N;
    CHECK(j["particles"][i] == expected);
  }
  CHECK(j["count"] == 3);
  CHECK(j["captured"] == 1);
  CHECK(j["captured_fraction"].get<double>() == Approx(1 / 3.0));
  CHECK(j["coverage_fraction"].get<double>() == 0.004);
  CHECK(j["detachments"] == 1);
  const auto& s = j["series"];
  for (const char* key : {"t_s", "captured", "captured_fraction", "coverage_fraction",
                          "detachments", "active", "pairs_in_range", "contacts"})
    CHECK(s[key].size() == 4);
  CHECK(s["t_s"][3].get<double>() == 3e-3);
  CHECK(s["active"] == nlohmann::json({3, 3, 3, 2}));
  CHECK(s["contacts"][3] == 1);
  CHECK(j["cost"]["steps"] == 300);
  CHECK(j["cost"]["particle_steps"] == 800);
  CHECK(j["cost"]["pair_checks"] == 55);
  CHECK(j["cost"]["wall_time_per_particle_step_s"].get<double>() == Approx(0.4 / 800));
  CHECK(j["cost"]["max_overlap_fraction"].get<double>() == 0.01);
  CHECK(j["parameters"] == params_to_json(r.base));
  const auto& w = j["swarm"];
  CHECK(w["count"] == 3);
  CHECK(w["seed"] == 42);
  CHECK(w["positions_um"][1][0].get<double>() == Approx(100));
  CHECK(w["diameters_um"][1].get<double>() == Approx(80));
  CHECK(w["diameter_range_um"][1].get<double>() == Approx(150));
  CHECK(w["pair"]["contact_model"] == "hertz");
  CHECK(w["pair"]["lubrication"] == false);
  CHECK(w["pair"]["lubrication_min_gap_nm"].get<double>() == Approx(20));
  // Defaults: no positions, no range.
  const nlohmann::json d = io::swarm_settings_json(SwarmSettings{});
  CHECK(d["positions_um"].is_null());
  CHECK(d["diameter_range_um"].is_null());
  CHECK(d["shapes"] == nlohmann::json::array());
  no_temporaries(out);
  fs::remove_all(out);
}

TEST_CASE("write_swarm: trajectories.csv is simulate's trajectory.csv per particle, long format",
          "[swarm_io]") {
  const SwarmResult r = small_swarm();
  const fs::path out = fresh_dir("csv");
  io::write_swarm(r, out.string());
  const auto csv = lines_of(slurp(out / "trajectories.csv"));
  std::vector<std::string> expected;
  for (const auto& p : r.particles) {
    const auto single = lines_of(io::trajectory_csv(p.result));
    if (expected.empty()) expected.push_back("particle," + single[0]);
    for (size_t k = 1; k < single.size(); ++k)
      expected.push_back(std::to_string(p.id) + "," + single[k]);
  }
  CHECK(csv.size() == 1 + 5 + 4 + 4);
  CHECK(csv == expected);
  const auto series = lines_of(slurp(out / "series.csv"));
  REQUIRE(series.size() == 5);
  CHECK(series[0] ==
        "t_s,captured,captured_fraction,coverage_fraction,detachments,active,"
        "pairs_in_range,contacts");
  CHECK(series[4] == "0.003,1,0.3333333333,0.004,1,2,3,1");
  fs::remove_all(out);
}

TEST_CASE("write_swarm: particles with different columns are refused before a file is written",
          "[swarm_io]") {
  SwarmResult r = small_swarm();
  r.particles[1].result.params.forces_on[0] = !r.particles[1].result.params.forces_on[0];
  const fs::path out = fresh_dir("mismatch");
  CHECK_THROWS_AS(io::write_swarm(r, out.string()), std::logic_error);
  CHECK(fs::is_empty(out));
  fs::remove_all(out);
}

TEST_CASE("write_swarm: experiment.toml is the base experiment and a [swarm] table that reads back",
          "[swarm_io]") {
  const SwarmResult r = small_swarm();
  const fs::path out = fresh_dir("toml");
  io::write_swarm(r, out.string());
  const std::string text = slurp(out / "experiment.toml");
  CHECK(text.rfind(params_to_toml(r.base), 0) == 0);
  const toml::table t = toml::parse(text);
  const toml::table& s = *t["swarm"].as_table();
  CHECK(s["count"].value<int64_t>() == 3);
  CHECK(s["seed"].value<int64_t>() == 42);
  const toml::array& pos = *s["positions_um"].as_array();
  REQUIRE(pos.size() == 3);
  for (size_t i = 0; i < 3; ++i)
    for (size_t k = 0; k < 3; ++k)
      CHECK((*pos[i].as_array())[k].value<double>().value() * 1e-6 ==
            Approx(r.settings.positions_m[i][k]).margin(1e-15));
  CHECK(s["cloud_radius_um"].value<double>().value() == Approx(600));
  CHECK(s["cloud_height_um"].value<double>().value() == Approx(300));
  CHECK(s["shapes"][2].value<std::string>() == "tetra");
  CHECK(s["diameters_um"].as_array()->size() == 2);
  CHECK(s["diameters_um"][1].value<double>().value() == Approx(80));
  CHECK(s["densities_kg_m3"][0].value<double>() == 2650.0);
  CHECK(s["diameter_range_um"][0].value<double>().value() == Approx(50));
  CHECK(s["diameter_range_um"][1].value<double>().value() == Approx(150));
  CHECK(s["sample_interval_s"].value<double>() == 1e-3);
  const PairSettings& p = r.settings.pair;
  CHECK(s["contact_model"].value<std::string>() == "hertz");
  CHECK(s["stiffness_N_m"].value<double>() == p.stiffness_N_m);
  CHECK(s["youngs_modulus_Pa"].value<double>() == p.youngs_modulus_Pa);
  CHECK(s["poisson_ratio"].value<double>() == p.poisson_ratio);
  CHECK(s["restitution"].value<double>() == p.restitution);
  CHECK(s["friction_coefficient"].value<double>() == p.friction_coefficient);
  CHECK(s["tangential_spring"].value<bool>() == p.tangential_spring);
  CHECK(s["tangential_stiffness_ratio"].value<double>() == p.tangential_stiffness_ratio);
  CHECK(s["lubrication"].value<bool>() == false);
  CHECK(s["lubrication_range_diameters"].value<double>() == p.lubrication_range_diameters);
  CHECK(s["lubrication_min_gap_nm"].value<double>().value() == Approx(20));
  // Defaults: what is not given is not written.
  const toml::table d = toml::parse(io::swarm_settings_toml(SwarmSettings{}));
  CHECK(!d["swarm"]["positions_um"]);
  CHECK(!d["swarm"]["diameter_range_um"]);
  CHECK(!d["swarm"]["shapes"]);
  CHECK(!d["swarm"]["cloud_radius_um"]);  // 0: the bubble radius
  fs::remove_all(out);
}

TEST_CASE("write_swarm_vtk: a Piece per particle present at each output time, and the bubble",
          "[swarm_io]") {
  const SwarmResult r = small_swarm();
  const fs::path out = fresh_dir("vtk");
  io::write_swarm(r, out.string());
  CHECK_THROWS_AS(io::write_swarm_vtk(r, out.string(), 0), InputError);  // would replace swarm.json
  const fs::path vtk = out / "vtk";
  REQUIRE(io::write_swarm_vtk(r, vtk.string(), 0) == 4);  // 0, 1, 2, 3 ms; event rows skipped
  const std::string pvd = slurp(vtk / "swarm.pvd");
  CHECK(count_of(pvd, "<DataSet ") == 4);
  CHECK(fs::exists(vtk / "bubble.vtp"));
  const size_t present[] = {3, 3, 3, 2};  // particle 1 passed at 2.4 ms
  for (size_t n = 0; n < 4; ++n) {
    const std::string file = "swarm_0000" + std::to_string(n) + ".vtp";
    CHECK(pvd.find("file=\"" + file + "\"") != std::string::npos);
    const std::string x = slurp(vtk / file);
    CHECK(count_of(x, "<Piece ") == present[n]);
    for (const char* tag : {"VTKFile", "PolyData", "FieldData", "Piece", "PointData", "CellData",
                            "Points", "Polys", "DataArray"})
      CHECK(count_of(x, std::string("<") + tag + " ") + count_of(x, std::string("<") + tag + ">") ==
            count_of(x, std::string("</") + tag + ">"));
    CHECK(count_of(x, "Name=\"particle_id\"") == present[n]);
    CHECK(count_of(x, "Name=\"attached\"") == present[n]);
  }
  // At 3 ms particle 0 is attached: its cells say 1; the tetrahedron has 4 cells.
  const std::string last = slurp(vtk / "swarm_00003.vtp");
  CHECK(last.find("NumberOfPolys=\"4\"") != std::string::npos);
  CHECK(last.find("Name=\"attached\" format=\"ascii\">\n1\n") != std::string::npos);
  CHECK(io::write_swarm_vtk(r, vtk.string(), 2e-3) == 3);  // 0, 2 and the last, 3 ms
  no_temporaries(out);
  fs::remove_all(out);
}
