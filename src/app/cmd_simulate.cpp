// `bubbledem simulate`: one trajectory, written to --out.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <numbers>

#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/run/collision_angle.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "bubbledem/io/run_writer.hpp"
#include "bubbledem/io/vtk_writer.hpp"

namespace bubbledem::app {
namespace {

// Logs the simulated time about once a second of wall time, so long runs show progress.
ProgressFn wall_clock_progress() {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [last](double t_s, int stage) {
    auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::seconds(1)) return;
    *last = now;
    spdlog::info("simulated {:.4f} s, stage {}", t_s, stage);
  };
}

void print_summary(const TrajectoryResult& r, const std::string& out) {
  auto ms = [](const std::optional<Sample>& s) {
    return s ? fmt::format("{:.3f} ms", s->t_s * 1e3) : std::string("-");
  };
  std::printf("shape %s, theta %.1f deg, x0 %.2f um: %s (%s)\n", r.shape_name.c_str(),
              r.params.contact_angle_rad * 180 / std::numbers::pi, r.params.x0_m * 1e6,
              r.captured ? "captured" : "not captured", end_reason_name(r.end_reason));
  std::printf("  terminal velocity   %.3f mm/s\n", r.terminal_velocity_m_s * 1e3);
  if (auto phi = r.collision_angle_deg())
    std::printf("  collision angle     %.3f deg at %.3f mm/s\n", *phi, r.events.C->speed() * 1e3);
  if (auto tau = r.induction_time_s()) std::printf("  induction time      %.3f ms\n", *tau * 1e3);
  std::printf("  events B %s, C %s, D %s, E %s, end %s\n", ms(r.events.B).c_str(),
              ms(r.events.C).c_str(), ms(r.events.D).c_str(), ms(r.events.E).c_str(),
              ms(r.events.end).c_str());
  std::printf("  %ld steps in %.2f s wall time\n", r.steps, r.wall_time_s);
  std::printf("wrote %s/trajectory.csv, summary.json, experiment.toml\n", out.c_str());
}

struct VtkOptions {
  bool on = false;
  double interval_ms = 1;
};

void add_vtk_options(CLI::App& cmd, VtkOptions& v) {
  cmd.add_flag("--vtk", v.on,
               "also write ParaView files to DIR/vtk/: particle.pvd (a time series of "
               "particle_NNNNN.vtp polydata, metres and seconds) and bubble.vtp");
  cmd.add_option("--vtk-interval-ms", v.interval_ms,
                 "simulated time between VTK snapshots, ms (events are always written; 0: every "
                 "sample)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
}

void write_vtk(const TrajectoryResult& r, const Shape& shape, const std::string& out,
               const VtkOptions& v) {
  if (!v.on) return;
  const size_t n = io::write_vtk_series(r, shape, out + "/vtk", v.interval_ms * 1e-3);
  std::printf("wrote %s/vtk/particle.pvd (%zu time steps) and bubble.vtp\n", out.c_str(), n);
}

}  // namespace

void register_simulate_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("simulate", "run one particle-bubble trajectory");
  opts->add_to(*cmd);
  cmd->add_option("--out", opts->out, "output directory (created; files replaced atomically)")
      ->required();
  auto vtk = std::make_shared<VtkOptions>();
  add_vtk_options(*cmd, *vtk);
  auto phi_deg = std::make_shared<std::optional<double>>();
  cmd->add_option("--collision-angle-deg", *phi_deg,
                  "find the release offset x0 whose collision angle is this (degrees; "
                  "bisection, phi grows with x0) and run it; excludes --x0-um");
  cmd->callback([opts, phi_deg, vtk]() {
    Params p = opts->resolve();
    Shape shape = resolve_shape(p.shape, p.particle_diameter_m);
    if (*phi_deg && opts->x0_um) throw InputError("--collision-angle-deg and --x0-um exclude each other");
    if (*phi_deg) check_collision_angle_deg(**phi_deg, "--collision-angle-deg");
    const Model m = compile(p, shape);
    RunSpec spec = run_spec(p);
    spec.offset_prefix_rows = true;
    std::optional<SettledStart> start;
    if (*phi_deg) {
      start = settle_freely(m);
      OffsetForAngle f = find_offset_for_angle(m, **phi_deg, *start);
      spec.x0_m = f.x0_m;
      std::printf("collision angle %.3f deg wanted: x0 = %.4f um gives %.3f deg (%d trajectories)\n",
                  **phi_deg, f.x0_m * 1e6, f.angle_deg, f.trajectories);
    }
    TrajectoryResult r = run_trajectory(m, spec, wall_clock_progress(), start ? &*start : nullptr);
    io::write_run(r, opts->out);
    print_summary(r, opts->out);
    write_vtk(r, shape, opts->out, *vtk);
    if (r.end_reason == EndReason::numerical)  // its files hold the run up to the last good state
      throw SimulationError(r.error + " (" + opts->out + "/summary.json has the last good state)");
  });
}

}  // namespace bubbledem::app
