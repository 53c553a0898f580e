#pragma once
// Sums the force laws into the linear system of one linearly implicit Euler step.
//
// The generalized velocity is u = (v, omega) (6 entries). Body forces (gravity, buoyancy,
// Stokes drag) act on the whole particle. Every contact with the bubble is a row (in the spirit
// of MuJoCo's constraint rows): its point, normal, gap, radius, the Jacobian J of the point's
// normal velocity v_n = J u, J = [n^T, (r x n)^T], r = point - x, its film state, and the
// damping and stiffness of each of its laws along J. The film law (film/film_law.hpp) appends
// the rows. The velocity-linear terms of the rows (lubrication, dashpot) sum into a damping
// matrix C = sum c J^T J, their springs (contact spring, capillary stiffness) into a
// stiffness matrix K = sum k J^T J, and the step is
//   (M + dt C + dt/2 C_drag + dt^2 K) u' = (M - dt/2 C_drag) u + dt F
// (in a flow, M's translational block carries the added mass C_A m_f: flow_inertia.hpp)
// stable for any dt however stiff lubrication gets (docs/model.md section 8: its relaxation
// time is ~2e-8 s at h = 0.5 nm; implicit Euler damps it without ringing), and second order in
// the Stokes relaxation (time m / 6 pi mu R = 1.8 ms) that sets the accuracy of settling and
// sliding. The pose advances with u'. Lubrication, whose coefficient varies as 1/h, is
// evaluated at the step's mid-point gap (use_midpoint_gap): at the start-of-step gap, drainage
// would run ~gap_fraction too fast.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/gap.hpp"

namespace bubbledem {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using RowJacobian = Eigen::Matrix<double, 1, 6>;

struct ParticleState {
  Eigen::Vector3d x, v, omega;  // centre of mass, its velocity, angular velocity (world)
};

struct FilmState {
  bool attached = false;
  double alpha_rad = 0;
};

// One contact row (see above). A row that tracks a gap is a contact point: the step size, the
// rupture and the honoured-step checks look at it. A squeeze film's resultant (film.model =
// "surface": the film's pressure centre and pressure-weighted direction) is a row that carries
// a damping only.
struct ContactRow {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // point of action (world)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // unit, from the bubble centre
  double gap_m = 0;
  double radius_m = 0;  // the lubrication radius of its squeeze film (R*, or R_eff); 0: none
  RowJacobian J = RowJacobian::Zero();
  bool tracks_gap = true;
  FilmState film;
  std::array<double, kForceCount> damping_N_s_m{};  // force_n = -damping v_n, per law
  std::array<double, kForceCount> stiffness_N_m{};  // d force_n / d(-h), per law
  double surface_stiffness_N_m = 0;  // |dF/dh| of its explicit surface forces (step control)
  // What its normal forces count for in the reported normal components (n_row . n of the
  // closest point; 1 for a law whose rows all report along their own normal).
  double along_reference = 1;

  // A row at a contact point: J from the lever arm point - x.
  static ContactRow at_point(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                             const Eigen::Vector3d& x, double gap_m, const FilmState& film);
  double damping(Force f) const { return damping_N_s_m[static_cast<int>(f)]; }
};

struct ForceAssembly {
  Vec6 F = Vec6::Zero();  // explicit generalized force (force; torque about the centre)
  Mat6 C_drag = Mat6::Zero();  // Stokes drag, translation and rotation: trapezoidal
  std::vector<ContactRow> rows;
  // The rows summed (sum_rows): stiff damping (implicit Euler) and gap stiffness.
  Mat6 C = Mat6::Zero();
  Mat6 K = Mat6::Zero();
  std::array<double, kForceCount> normal_N{};  // explicit normal components (n . F)
  // The liquid's velocity and half its vorticity at the centre of mass (flow.model): the drag
  // acts on u - liquid (docs/flow.md). Zero in quiescent liquid.
  Vec6 liquid = Vec6::Zero();
  // The liquid's acceleration Du/Dt at the centre of mass (flow_inertia.hpp) and the fictitious
  // force of the motion about the bubble (step.cpp): what the added mass's column needs.
  Eigen::Vector3d liquid_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d frame_force = Eigen::Vector3d::Zero();
  // C_drag is the volume-equivalent sphere's (its normal component 6 pi mu R v_n); false: a
  // law's own (the clump's pebbles), its normal component taken from C_drag.
  bool sphere_drag = true;

  // The first row that tracks a gap: the particle's closest point (its J gives v_n).
  const ContactRow& contact() const;
  // A law's damping summed over the rows.
  double damping(Force f) const;
};

// Every row's laws summed into C and K, in row order and, within a row, in the laws' order.
void sum_rows(ForceAssembly& a);

// Re-evaluates each lubricated row's coefficient at the gap h + v_n dt / 2 (kept above h / 2),
// v_n its own normal velocity at u, and corrects C by the difference.
void use_midpoint_gap(ForceAssembly& a, const Params& p, const Derived& d, const Vec6& u,
                      double dt);

// The normal component of every force at the end of a step, with damping terms evaluated
// at the new velocity u' (what the step actually applied), each along its own row.
std::array<double, kForceCount> normal_components(const ForceAssembly& a, const Vec6& u_new,
                                                  const Eigen::Vector3d& n, const Derived& d,
                                                  const Params& p);

}  // namespace bubbledem
