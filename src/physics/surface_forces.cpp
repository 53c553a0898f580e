#include "bubbledem/physics/surface_forces.hpp"

#include <algorithm>
#include <cmath>

namespace bubbledem {

SeiLaws sei_laws(const Params& p, const Derived& d) {
  SeiLaws l;
  l.A_J = d.A_J;
  l.K_J = d.K_J;
  l.eps_r = p.relative_permittivity;
  l.kappa_1_m = d.kappa_1_m;
  l.psi_p_V = d.psi_p_V;
  l.psi_b_V = d.psi_b_V;
  l.cutoff_m = p.surface_force_cutoff_m;
  l.van_der_waals = p.on(Force::van_der_waals);
  l.double_layer = p.on(Force::double_layer);
  l.hydrophobic = p.on(Force::hydrophobic);
  return l;
}

SurfaceFilmForces surface_film_forces(const Params& p, const Derived& d, const SurfaceFilm& film,
                                      const Eigen::Vector3d& x, const Gap& gap) {
  SurfaceFilmForces out;
  if (gap.h_m >= d.h_L) return out;
  SeiResult r = integrate_surface(*film.geometry, sei_laws(p, d), film.rotation, x,
                                  p.bubble_radius_m, gap.h_m);
  out.force = r.force;
  out.torque = r.torque;
  out.lubrication_radius_m = r.lubrication_radius_m;
  // |dF/dh| as for the paper's laws: 2F/h for the inverse-square (integrated) forces, about
  // 2 kappa F for the double layer.
  double h = gap.h_m;
  if (h > p.surface_force_cutoff_m)
    out.stiffness_N_m = 2 * (std::abs(r.force[0].dot(gap.n)) + std::abs(r.force[2].dot(gap.n))) / h +
                        2 * d.kappa_1_m * std::abs(r.force[1].dot(gap.n));
  return out;
}

}  // namespace bubbledem
