#include "run/out_of_range.hpp"

#include <algorithm>

#include "bubbledem/physics/flow_fields.hpp"

namespace bubbledem {
namespace {

// The least distance from the origin of the segment a + s b, s in [0, 1] (2-D).
double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double bb = b.squaredNorm();
  const double s = bb > 0 ? std::clamp(-a.dot(b) / bb, 0.0, 1.0) : 0.0;
  return (a + s * b).norm();
}

}  // namespace

bool out_of_range_for_good(const Model& m, const ParticleState& s) {
  const Params& p = m.params;
  if (m.flow || s.x.z() >= 0 || s.v.z() >= 0) return false;
  const double v_s = settling_speed_m_s(p, m.derived);
  double sinking = p.on(Force::gravity) ? 1.0 : 0.0;  // g' = v_s / tau
  if (p.on(Force::buoyancy)) sinking -= p.liquid_density_kg_m3 / p.particle_density_kg_m3;
  if (v_s <= 0 || sinking <= 0) return false;
  // the velocity relaxation time m / 6 pi mu R, with the added mass when it is on
  const Derived& d = m.derived;
  const double tau_s =
      v_s / (p.gravity_m_s2 * sinking) * (d.inertial_mass_kg() / d.mass_kg);
  const double axis_m = segment_distance(s.x.head<2>(), s.v.head<2>() * tau_s);
  const double reach_m =
      p.bubble_radius_m + m.circumscribed_radius_m() + p.edge_radius_m + m.derived.h_L;
  return s.x.z() * s.x.z() + axis_m * axis_m > reach_m * reach_m;
}

}  // namespace bubbledem
