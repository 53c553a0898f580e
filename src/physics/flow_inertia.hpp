#pragma once
// The liquid's inertia on a particle in the bubble's steady flow (Maxey & Riley 1983; docs/flow.md,
// "Forces in a flow"), besides the drag:
//   the undisturbed-flow (pressure-gradient) force   m_f Du/Dt        forces.fluid_acceleration
//   the added mass                                   C_A m_f (Du/Dt - dv/dt)   forces.added_mass
// with m_f = rho_l V the liquid the particle displaces, Du/Dt = (u . grad) u of the steady field
// at the centre, C_A = 1/2 (a sphere; a polyhedron's volume-equivalent sphere). The hydrostatic
// part of the pressure gradient is the buoyancy, already a force of its own. The -C_A m_f dv/dt
// part is implicit: it is the mass matrix's M + C_A m_f (step.cpp), so a neutrally buoyant
// particle (m = m_f) moving with the liquid, dv/dt = Du/Dt, stays with it. No history (Basset)
// or lift (Saffman) force: docs/flow.md says why.
#include <Eigen/Core>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/force_model.hpp"

namespace bubbledem {

// The explicit parts, (1 + C_A) m_f Du/Dt with the switches that are on, into a.F, and their
// normal components along n into a.normal_N (the added mass's is completed by
// added_mass_normal_N once dv/dt is known). Stores Du/Dt in a.liquid_acceleration.
void add_flow_inertia(const Params& p, const Derived& d, const Eigen::Vector3d& du_dt_m_s2,
                      const Eigen::Vector3d& n, ForceAssembly& a);

// C_A m_f (Du/Dt - dv/dt) . n, the added mass's normal component over a step with the
// particle's acceleration dv/dt.
double added_mass_normal_N(const Derived& d, const ForceAssembly& a,
                           const Eigen::Vector3d& dv_dt_m_s2, const Eigen::Vector3d& n);

}  // namespace bubbledem
