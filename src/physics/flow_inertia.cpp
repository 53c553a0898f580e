// The Maxey-Riley forces of the liquid's acceleration (flow_inertia.hpp, docs/flow.md).
#include "physics/flow_inertia.hpp"

namespace bubbledem {

void add_flow_inertia(const Params& p, const Derived& d, const Eigen::Vector3d& du_dt,
                      const Eigen::Vector3d& n, ForceAssembly& a) {
  a.liquid_acceleration = du_dt;
  if (p.on(Force::fluid_acceleration)) {
    const Eigen::Vector3d f = d.fluid_mass_kg * du_dt;
    a.F.head<3>() += f;
    a.normal_N[static_cast<int>(Force::fluid_acceleration)] = f.dot(n);
  }
  if (p.on(Force::added_mass)) a.F.head<3>() += d.added_mass_kg * du_dt;
}

double added_mass_normal_N(const Derived& d, const ForceAssembly& a, const Eigen::Vector3d& dv_dt,
                           const Eigen::Vector3d& n) {
  return d.added_mass_kg * (a.liquid_acceleration - dv_dt).dot(n);
}

}  // namespace bubbledem
