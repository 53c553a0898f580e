// `bubbledem efficiency`: the collision, attachment and collection efficiencies of a particle
// meeting the rising bubble, beside the textbook correlations (docs/flow.md).
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "bubbledem/base/files.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/run/efficiency_json.hpp"
#include "bubbledem/run/efficiency.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem::app {
namespace {

void run(const RunOptions& opts) {
  Params p = opts.resolve();
  Shape shape = resolve_shape(p.shape, p.particle_diameter_m);
  const Model m = compile(p, shape);  // refuses a flow this build lacks before anything runs
  auto progress = [](const std::string& phase, int i, int n) {
    if (n > 0)
      std::fprintf(stderr, "efficiency: %s trajectory %d of %d\n", phase.c_str(), i + 1, n);
    else
      std::fprintf(stderr, "efficiency: %s trajectory %d (bisection)\n", phase.c_str(), i + 1);
  };
  EfficiencyResult e = find_efficiency(m, progress);
  io::ensure_directory(opts.out);
  io::write_file_atomic(opts.out + "/efficiency.json",
                        efficiency_json(e, m.params, shape).dump(2) + "\n");
  std::printf("E_c %.5g, E_a %.4g (%d of %d captured), E %.5g; x_g %.3f um; Re %.1f; "
              "Sutherland %.4g, Gaudin %.4g, Yoon-Luttrell %.4g, Weber-Paddock %.4g; "
              "%d trajectories\nwrote %s/efficiency.json\n",
              e.collision_efficiency, e.attachment_efficiency, e.samples_captured, e.samples,
              e.collection_efficiency, e.grazing_offset_m * 1e6, e.reynolds,
              e.correlations.sutherland, e.correlations.gaudin, e.correlations.yoon_luttrell,
              e.correlations.weber_paddock, e.trajectories, opts.out.c_str());
}

}  // namespace

void register_efficiency_command(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand(
      "efficiency", "collision, attachment and collection efficiencies E_c, E_a, E = E_c E_a of "
                    "the particle meeting the rising bubble (flow.model, "
                    "bubble.rise_velocity_mm_s; docs/flow.md), with the grazing offset (um), "
                    "the bubble's Reynolds number and the Sutherland, Gaudin, Yoon-Luttrell and "
                    "Weber-Paddock correlations");
  opts->add_to(*cmd);
  cmd->remove_option(cmd->get_option("--x0-um"));  // x0 is what the search varies
  cmd->add_option("--out", opts->out, "output directory: efficiency.json")->required();
  cmd->callback([opts]() { run(*opts); });
}

}  // namespace bubbledem::app
