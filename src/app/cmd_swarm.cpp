// `bubbledem swarm`: many particles at once against the bubble (docs/swarm.md).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/io/swarm_writer.hpp"
#include "bubbledem/run/swarm.hpp"

namespace bubbledem::app {
namespace {

struct SwarmOptions {
  std::string experiment, out;
  std::vector<std::string> settings;
  bool vtk = false;
  double vtk_interval_ms = 1;
};

// Logs the simulated time about once a second of wall time.
SwarmProgressFn progress_log(int count) {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(std::chrono::steady_clock::now());
  return [last, count](double t_s, int captured, int active) {
    auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::seconds(1)) return;
    *last = now;
    spdlog::info("simulated {:.4f} s: {} of {} captured, {} still moving", t_s, captured, count, active);
  };
}

int numerical_failures(const SwarmResult& r) {
  int n = 0;
  for (const auto& p : r.particles) n += p.result.end_reason == EndReason::numerical;
  return n;
}

void print_summary(const SwarmResult& r, const SwarmOptions& o) {
  const double t = r.series.back().t_s;
  std::printf("swarm of %zu: %d captured (%.1f %%), coverage %.4f, %d detachments at t = %.4f s\n",
              r.particles.size(), r.captured(), 100.0 * r.captured() / r.particles.size(),
              r.coverage_fraction(), r.series.back().detachments, t);
  std::printf("  %ld steps, %ld particle-steps, %ld pair checks in %.2f s wall time "
              "(%.3g s per particle-step); deepest overlap %.3g of R*\n",
              r.steps, r.particle_steps, r.pair_checks, r.wall_time_s,
              r.wall_time_s / std::max(1L, r.particle_steps), r.max_overlap_fraction);
  std::printf("wrote %s/swarm.json, series.csv, trajectories.csv, experiment.toml\n", o.out.c_str());
}

void run(const SwarmOptions& o) {
  SwarmExperiment x = load_swarm_experiment(o.experiment, o.settings);
  SwarmResult r = run_swarm(x.base, x.swarm, progress_log(x.swarm.count));
  io::write_swarm(r, o.out);
  if (o.vtk) {
    const size_t n = io::write_swarm_vtk(r, o.out + "/vtk", o.vtk_interval_ms * 1e-3);
    std::printf("wrote %s/vtk/swarm.pvd (%zu time steps) and bubble.vtp\n", o.out.c_str(), n);
  }
  print_summary(r, o);
  if (int n = numerical_failures(r))
    throw SimulationError(std::to_string(n) + " particle(s) ended numerical (their summaries in " +
                          o.out + "/swarm.json say why); the others' results are written");
}

}  // namespace

void register_swarm_command(CLI::App& app) {
  auto o = std::make_shared<SwarmOptions>();
  auto* cmd = app.add_subcommand(
      "swarm", "many particles at once: capture and coverage against time (docs/swarm.md)");
  cmd->add_option("experiment", o->experiment,
                  "experiment file with a [swarm] table (count, seed, positions_um, ...)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output directory (created; files replaced atomically)")->required();
  cmd->add_option("--set", o->settings,
                  "key=value over the file (TOML syntax; swarm.KEY for the [swarm] table)");
  cmd->add_flag("--vtk", o->vtk,
                "also write DIR/vtk/swarm.pvd: every particle's hull per snapshot, with "
                "particle_id and attached, for ParaView");
  cmd->add_option("--vtk-interval-ms", o->vtk_interval_ms, "simulated time between VTK snapshots, ms")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->callback([o]() { run(*o); });
}

}  // namespace bubbledem::app
