// `bubbledem capture-map`: capture over the whole release plane for one orientation
// (capture_map.hpp), as capture_map.json and capture_map.png.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <numbers>

#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/run/capture_map.hpp"
#include "bubbledem/base/task_pool.hpp"
#include "bubbledem/shape.hpp"
#include "bubbledem/base/files.hpp"
#include "bubbledem/render/capture_map_image.hpp"

namespace bubbledem::app {
namespace {

struct MapCli {
  RunOptions run;
  int azimuths = 36;
  int jobs = 0;
  std::optional<double> x0_um;  // refused: the map sets the release point
};

std::string clock_text(double s) {
  long t = static_cast<long>(s + 0.5);
  return fmt::format("{}:{:02}", t / 60, t % 60);
}

// One line per finished ray on stderr: rays done, elapsed, estimated time left.
std::function<void(int, int)> progress() {
  auto start = std::chrono::steady_clock::now();
  return [start](int done, int total) {
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "capture map: %d/%d rays, elapsed %s, left ~%s\n", done, total,
                 clock_text(s).c_str(), clock_text(s / done * (total - done)).c_str());
  };
}

std::string title(const Params& p, const Shape& shape) {
  return fmt::format("{}{}, theta {:.1f} deg, film model {}", shape.name,
                     shape.is_sphere ? "" : fmt::format(" posture {}", p.posture),
                     p.contact_angle_rad * 180 / std::numbers::pi,
                     setting_text(p, "film.model"));
}

void run(const MapCli& cli) {
  if (cli.x0_um)
    throw InputError("--x0-um: capture-map sets the release point itself (rays from the "
                     "bubble's axis); choose the rays with --azimuths");
  Params p = cli.run.resolve();
  Shape shape = resolve_shape(p.shape, p.particle_diameter_m);
  CaptureMapOptions o{cli.azimuths, cli.jobs > 0 ? cli.jobs : hardware_jobs(), progress()};
  CaptureMap m = compute_capture_map(p, shape, o);
  render::Image img = render::capture_map_image(m, title(p, shape));
  const std::string& out = cli.run.out;
  io::ensure_directory(out);
  io::write_file_atomic(out + "/capture_map.json", capture_map_json(m, p, shape).dump(2) + "\n");
  render::write_png(img, out + "/capture_map.png");
  std::printf("%s: captured area %.2f %% of pi R_b^2, (R_c/R_b)^2 along +x %.2f %% (R_c %.2f um); "
              "%d rays, %d trajectories\nwrote %s/capture_map.json and capture_map.png\n",
              title(p, shape).c_str(), m.area_fraction * 100, m.paper_probability * 100,
              m.paper_offset_m * 1e6, cli.azimuths, m.trajectories, out.c_str());
}

}  // namespace

void register_capture_map_command(CLI::App& app) {
  auto cli = std::make_shared<MapCli>();
  auto* cmd = app.add_subcommand(
      "capture-map",
      "capture over the whole release plane (x0, y0 in um) for one orientation: rays from the "
      "bubble's axis scanned every critical.scan_step_um and every capture edge bisected to "
      "critical.tolerance_um; captured area fraction, collision angle (deg) and induction time "
      "(ms) per point; capture_map.json and capture_map.png");
  cli->run.add_to(*cmd);
  cmd->remove_option(cmd->get_option("--x0-um"));  // the map sets the release point
  cmd->add_option("--x0-um", cli->x0_um, "")->group("");  // hidden: refused with a message
  cmd->add_option("--azimuths", cli->azimuths,
                  "number of rays, at 360/N deg apart from +x towards +y (default 36: every 10 deg)")
      ->check(CLI::Range(1, 3600));
  cmd->add_option("--jobs", cli->jobs, "worker threads (default 0: all hardware threads; results "
                                       "do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", cli->run.out, "output directory: capture_map.json and capture_map.png")
      ->required();
  cmd->callback([cli]() { run(*cli); });
}

}  // namespace bubbledem::app
