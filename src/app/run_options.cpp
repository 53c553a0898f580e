#include "app/run_options.hpp"

#include <cmath>
#include <cstdio>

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
  Params p;
  if (!experiment.empty()) apply_experiment_file(p, experiment);
  if (!shape.empty()) set_key(p, "shape.name", shape, {"--shape", 0, ""});
  if (theta_deg) {
    set_key(p, "chemistry.contact_angle_deg", *theta_deg, {"--theta-deg", 0, ""});
    for (double row : {35.6, 55.4, 85.7})
      if (std::abs(*theta_deg - row) < 1e-9) {
        p.particle_potential_V = p.hamaker_J = p.hydrophobic_constant_J = std::nullopt;
      }
  }
  if (x0_um) set_key(p, "release.x0_um", *x0_um, {"--x0-um", 0, ""});
  if (posture) set_key(p, "release.posture", std::int64_t{*posture}, {"--posture", 0, ""});
  for (const auto& s : settings) apply_setting(p, s);
  validate(p);
  resolve_chemistry(p);
  return p;
}

}  // namespace bubbledem::app
