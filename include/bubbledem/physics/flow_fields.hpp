#pragma once
// The analytic flows past the bubble (docs/flow.md, ../shared/MODEL.md section 13), the one
// place that turns flow.model into a field (make_flow), the bubble's rise velocity, and the
// liquid's motion at a point in world coordinates.
//
// Signs (flow_field.hpp): theta from the upstream axis +z, the liquid streaming to -z far away,
//   psi = 1/2 sin^2(theta) f(r) >= 0,  u_r = -psi_theta / (r^2 sin theta) = -cos(theta) f / r^2,
//   u_theta = psi_r / (r sin theta) = sin(theta) f' / (2 r),
//   omega_phi = (1/r) [d(r u_theta)/dr - du_r/dtheta] = sin(theta) / (2 r) (f'' - 2 f / r^2).
// (MODEL.md's u_r = +psi_theta / (r^2 sin theta) would stream the liquid upwards for f = r^2.)
#include <Eigen/Core>
#include <memory>
#include <string>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/flow_field.hpp"

namespace bubbledem {

// psi = 1/2 sin^2(theta) f(r) with f(1) = 0 (no flow through the surface):
//   stokes     f = r^2 - 3r/2 + 1/(2r)  (creeping flow, no slip: f'(1) = 0)
//   hadamard   f = r^2 - r              (creeping flow, zero shear stress: f''(1) = 2 f'(1))
//   potential  f = r^2 - 1/r            (irrotational)
class AnalyticFlow final : public AxisymmetricFlow {
 public:
  enum class Kind { stokes, hadamard, potential };
  explicit AnalyticFlow(Kind kind) : kind_(kind) {}
  FlowLocal at(double r, double theta) const override;
  std::string name() const override;
  // f(r) and its first two derivatives.
  double f(double r) const;
  double df(double r) const;
  double d2f(double r) const;

 private:
  Kind kind_;
};

// The flow of p.flow_model: null for "quiescent"; the analytic fields; "computed": the
// Navier-Stokes flow at the bubble's Reynolds number (computed_flow.hpp; from the disk cache,
// or solved in seconds). The only place a flow model's name becomes a field.
std::shared_ptr<const AxisymmetricFlow> make_flow(const Params& p);
// What make_flow would refuse, without building the field (no Navier-Stokes solve): an
// unsolvable "terminal", a computed flow's Reynolds number outside [1, 400]. Throws InputError.
void check_flow(const Params& p);

// The bubble's terminal rise velocity: the drag of a sphere of air (its density neglected,
// 0.1 % of the liquid's) balancing its buoyancy, rho_l g (4/3) pi R_b^3 = 1/2 rho_l U^2 C_d pi R_b^2,
// with Schiller-Naumann's C_d = 24/Re (1 + 0.15 Re^0.687) for an immobile surface and Mei,
// Klausner & Lawrence's (1994) C_d = 16/Re {1 + [8/Re + 1/2 (1 + 3.315/sqrt(Re))]^-1} for a
// mobile one, Re = 2 R_b U / nu; solved by bisection. Throws InputError without gravity.
double terminal_rise_velocity_m_s(const Params& p);
double drag_coefficient(BubbleSurface surface, double reynolds);
// bubble.rise_velocity_mm_s, or the terminal velocity when it is "terminal".
double rise_velocity_m_s(const Params& p);

// The particle's Stokes settling speed w_s, positive downwards: (gravity + buoyancy) / 6 pi mu R
// with the forces that are on (0 with the drag off).
double settling_speed_m_s(const Params& p, const Derived& d);

// The liquid's velocity, half its vorticity (the rotation rate of a small fluid element) and
// its acceleration at the world point x, for a bubble of radius R_b rising at U (z up, the bubble at the origin).
struct LiquidMotion {
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d spin_rad_s = Eigen::Vector3d::Zero();  // 1/2 curl u
  double psi_m3_s = 0;                                   // the stream function, U R_b^2 psi
  // Du/Dt = (u . grad) u: the steady field's acceleration following the liquid.
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();
};
LiquidMotion liquid_motion(const AxisymmetricFlow& flow, double U_m_s, double R_b_m,
                           const Eigen::Vector3d& x_m);

}  // namespace bubbledem
