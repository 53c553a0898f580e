#pragma once
// The steady axisymmetric flow of the liquid past the bubble, in the bubble's frame
// (docs/model.md, ../shared/MODEL.md section 13): the interface every flow model implements,
// the analytic ones (stokes, hadamard, potential) and the computed Navier-Stokes one.
//
// Dimensionless: lengths in R_b, velocities in the rise velocity U, the stream function psi in
// U R_b^2, the vorticity in U / R_b. Spherical polar (r, theta) about the bubble's centre, theta
// measured from the upstream axis (+z, where the liquid comes from); the liquid streams from +z
// to -z far away. Velocity components are signed along the unit vectors e_r (outward) and
// e_theta (towards increasing theta); the azimuthal vorticity along e_phi = e_r x e_theta.
// Far away: u -> -e_z, i.e. u_r -> -cos(theta), u_theta -> sin(theta).
#include <memory>
#include <string>

namespace bubbledem {

struct FlowLocal {
  double psi = 0;            // stream function, U R_b^2 (0 on the axis and on the bubble)
  double u_r = 0;            // radial velocity, U
  double u_theta = 0;        // polar velocity, U
  double vorticity_phi = 0;  // azimuthal vorticity, U / R_b
  // The velocity's derivatives, U / R_b (per unit r) and U (per radian): the exact derivatives
  // of the u_r, u_theta above (for the computed flow, of its interpolant).
  double du_r_dr = 0, du_r_dtheta = 0, du_theta_dr = 0, du_theta_dtheta = 0;
};

// The steady field's convective acceleration (u . grad) u at the point, in U^2 / R_b:
//   a_r = u_r du_r/dr + (u_theta / r) du_r/dtheta - u_theta^2 / r,
//   a_theta = u_r du_theta/dr + (u_theta / r) du_theta/dtheta + u_r u_theta / r.
struct FlowAcceleration {
  double a_r = 0, a_theta = 0;
};
inline FlowAcceleration convective_acceleration(const FlowLocal& l, double r) {
  return {l.u_r * l.du_r_dr + l.u_theta / r * l.du_r_dtheta - l.u_theta * l.u_theta / r,
          l.u_r * l.du_theta_dr + l.u_theta / r * l.du_theta_dtheta + l.u_r * l.u_theta / r};
}

class AxisymmetricFlow {
 public:
  virtual ~AxisymmetricFlow() = default;
  // r >= 1 (on or outside the bubble's surface), 0 <= theta <= pi. The velocity is continuous
  // with its derivatives (the analytic fields are smooth; the computed one is a C1 interpolant
  // of the stream function whose velocity derivatives are those of the interpolant).
  virtual FlowLocal at(double r, double theta) const = 0;
  // "stokes", "hadamard", "potential", "computed".
  virtual std::string name() const = 0;
};

}  // namespace bubbledem
