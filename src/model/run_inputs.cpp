// The inputs of one run (command line or Python) resolved over the defaults.
#include <cmath>

#include "bubbledem/config.hpp"

namespace bubbledem {

Params resolve_run_inputs(const RunInputs& in) {
  Params p;
  if (!in.experiment.empty()) apply_experiment_file(p, in.experiment);
  if (!in.shape.empty()) set_key(p, "shape.name", in.shape, {"--shape", 0, ""});
  if (in.theta_deg) {
    set_key(p, "chemistry.contact_angle_deg", *in.theta_deg, {"--theta-deg", 0, ""});
    for (double row : {35.6, 55.4, 85.7})
      if (std::abs(*in.theta_deg - row) < 1e-9) {
        p.particle_potential_V = p.hamaker_J = p.hydrophobic_constant_J = std::nullopt;
      }
  }
  if (in.x0_um) set_key(p, "release.x0_um", *in.x0_um, {"--x0-um", 0, ""});
  if (in.posture) set_key(p, "release.posture", *in.posture, {"--posture", 0, ""});
  for (const auto& s : in.assignments) apply_setting(p, s);
  for (const auto& [key, value] : in.settings) set_key(p, key, *value, {"--set", 0, key});
  validate(p);
  resolve_chemistry(p);
  return p;
}

}  // namespace bubbledem
