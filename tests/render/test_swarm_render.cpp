// `bubbledem render` of a swarm directory: every particle present drawn at its pose, attached
// ones in their own colour, and bad swarm directories refused with the file named and nothing
// written.
#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <sstream>

#include "bubbledem/error.hpp"
#include "bubbledem/io/swarm_writer.hpp"
#include "bubbledem/render/image.hpp"
#include "render/swarm_data.hpp"
#include "bubbledem/run/swarm.hpp"
#include "bubbledem/swarm_settings.hpp"
#include "render/render_fixture.hpp"
#include "render/swarm_renderer.hpp"

using Catch::Matchers::Contains;
using namespace render_test;
namespace br = bubbledem::render;

namespace {


// Two particles of 100 um at a 500 um bubble: particle 0 released just above its top lands and
// attaches; particle 1, 1.5 mm off the axis, settles past it and stays free.
const fs::path& small_swarm() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("swarm_two");
    fs::create_directories(d.parent_path());
    const fs::path toml = d.string() + ".toml";
    std::ofstream(toml) << "[run]\nmax_time_s = 0.3\n[swarm]\ncount = 2\n"
                           "positions_um = [[0, 0, 720], [1500, 0, 720]]\n"
                           "sample_interval_s = 0.005\n";
    const auto x = bubbledem::load_swarm_experiment(toml.string(), {});
    bubbledem::io::write_swarm(bubbledem::run_swarm(x.base, x.swarm), d.string());
    return d;
  }();
  return dir;
}

bool is_free_colour(br::Rgb c) { return c.r > 40 && c.g > 0.6 * c.r && c.b < 0.8 * c.r; }
bool is_attached_colour(br::Rgb c) { return c.r > 40 && c.g < 0.45 * c.r && c.b < 0.4 * c.r; }

// A copy of the small swarm whose trajectories.csv has `edit` applied to its text.
fs::path corrupted_swarm(const std::string& name, const std::function<std::string(std::string)>& edit) {
  const fs::path d = fresh_dir("swarm_corrupt_" + name);
  fs::create_directories(d);
  for (const char* f : {"trajectories.csv", "swarm.json", "experiment.toml", "series.csv"})
    fs::copy_file(small_swarm() / f, d / f);
  const std::string csv = edit(slurp(d / "trajectories.csv"));
  std::ofstream(d / "trajectories.csv", std::ios::binary | std::ios::trunc) << csv;
  return d;
}

void expect_rejected(const fs::path& dir, const std::string& args, const std::string& message) {
  const fs::path out = fresh_dir("swarm_rejected_out");
  const Cli r = run_cli("render " + dir.string() + " --at end " + args + " --out " + out.string());
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains(message));
  CHECK_FALSE(fs::exists(out));
}

}  // namespace

TEST_CASE("render of a swarm: each particle at its pose, attached ones in their colour",
          "[swarm_render]") {
  const br::SwarmData swarm = br::load_swarm(small_swarm().string());
  REQUIRE(swarm.particles.size() == 2);
  const double t = swarm.t_last_s;
  br::ViewOptions view;
  view.width_px = 320;
  view.height_px = 240;
  const br::SwarmRenderer renderer(swarm, view);
  const auto poses = renderer.poses_at(t);
  REQUIRE(poses.size() == 2);
  CHECK(poses[0].pose.attached);
  CHECK_FALSE(poses[1].pose.attached);

  const fs::path out = fresh_dir("swarm_frame");
  const Cli r = run_cli("render " + small_swarm().string() + " --at end --width 320 --height 240 --out " +
                        out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.output, Contains("swarm of 2"));
  const br::Image img = br::read_png((out / "frame_0000.png").string());
  CHECK(img.width == 320);
  CHECK(img.height == 240);
  for (const auto& p : poses) {
    const Eigen::Vector3d px = renderer.camera().project(p.pose.x);
    const br::Rgb c = img.at(int(px.x()), int(px.y()));
    INFO("particle " << p.index << " at pixel " << px.x() << ", " << px.y() << ": " << int(c.r)
                     << " " << int(c.g) << " " << int(c.b));
    CHECK((p.pose.attached ? is_attached_colour(c) : is_free_colour(c)));
  }
  CHECK_FALSE(fs::exists(out / "frame_0001.png"));
}

TEST_CASE("render of a swarm: bad directories and one-particle options refused",
          "[swarm_render]") {
  SECTION("cut in the middle of a row") {
    const fs::path d = corrupted_swarm("mid_row", [](std::string s) { return s.substr(0, s.size() - 9); });
    expect_rejected(d, "", "trajectories.csv:");
    CHECK_THROWS_AS(br::load_swarm(d.string()), bubbledem::InputError);
  }
  SECTION("cut at a line boundary") {
    const fs::path d = corrupted_swarm("line", [](std::string s) {
      s.pop_back();
      return s.substr(0, s.rfind('\n') + 1);
    });
    expect_rejected(d, "", "trajectories.csv: the last row of particle 1");
  }
  SECTION("a particle id not in swarm.json") {
    const fs::path d = corrupted_swarm("id", [](std::string s) {
      const size_t row = s.find('\n') + 1;
      return s.substr(0, row) + "7" + s.substr(s.find(',', row));
    });
    expect_rejected(d, "", "trajectories.csv:2: column particle: particle 7 is not in swarm.json");
  }
  SECTION("a column missing") {
    const fs::path d = corrupted_swarm("column", [](std::string s) {
      const size_t at = s.find(",qw,");
      return s.substr(0, at) + ",qW," + s.substr(at + 4);
    });
    expect_rejected(d, "", "trajectories.csv:1: the header lacks column 'qw'");
  }
  SECTION("options for one particle") {
    expect_rejected(small_swarm(), "--figure8", "--figure8 is not available for a swarm");
    expect_rejected(small_swarm(), "--path", "--path is not available for a swarm");
    expect_rejected(small_swarm(), "--camera follow", "--camera follow is not available");
    expect_rejected(small_swarm(), "--at D", "events B, C, D and E are each particle's own");
  }
}
