#include "app/run_options.hpp"

#include "bubbledem/config.hpp"

namespace bubbledem::app {

void RunOptions::add_to(CLI::App& cmd) {
  cmd.add_option("experiment", experiment, "experiment file (TOML); keys: `bubbledem config --defaults`")
      ->check(CLI::ExistingFile);
  cmd.add_option("--shape", shape, "sphere | irregular-a..f | a mesh file (sets shape.name)");
  cmd.add_option("--theta-deg", theta_deg,
                 "contact angle in degrees; 35.6, 55.4 or 85.7 select that row of Table 2 "
                 "(another angle needs chemistry.* given with --set)");
  cmd.add_option("--x0-um", x0_um, "release offset along +x in micrometres (release.x0_um)");
  cmd.add_option("--posture", posture, "release posture index 0..11 (release.posture)");
  cmd.add_option("--set", settings, "override any key: --set key=value (repeatable)");
}

Params RunOptions::resolve() const {
  RunInputs in{experiment, shape, theta_deg, x0_um, std::nullopt, settings, {}};
  if (posture) in.posture = *posture;
  return resolve_run_inputs(in);
}

}  // namespace bubbledem::app
