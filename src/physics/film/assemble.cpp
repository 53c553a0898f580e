// One step's forces: body forces, then the film law's rows or the attached row (film_law.hpp).
#include "bubbledem/physics/model.hpp"
#include "physics/film/film_law.hpp"
#include "physics/film/row_builder.hpp"
#include "physics/forces.hpp"

namespace bubbledem {
namespace {

void at_centre(const Params& p, ForceAssembly& a, const Gap& gap, Force f,
               const Eigen::Vector3d& force) {
  if (!p.on(f)) return;
  a.F.head<3>() += force;
  a.normal_N[static_cast<int>(f)] = force.dot(gap.n);
}

void add_body_forces(ForceAssembly& a, const Params& p, const Derived& d, const Gap& gap,
                     const FilmState& film) {
  double g = p.gravity_m_s2;
  at_centre(p, a, gap, Force::gravity,
            {0, 0, forces::gravity_z_N(d.R, p.particle_density_kg_m3, g)});
  at_centre(p, a, gap, Force::buoyancy,
            {0, 0, forces::buoyancy_z_N(d.R, p.liquid_density_kg_m3, g, film.alpha_rad)});
  if (p.on(Force::drag)) {
    Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    a.C_drag.topLeftCorner<3, 3>() =
        forces::stokes_drag_coefficient_N_s_m(p.viscosity_Pa_s, d.R) * I;
    a.C_drag.bottomRightCorner<3, 3>() =
        forces::rotational_drag_coefficient_N_m_s(p.viscosity_Pa_s, d.R) * I;
  }
}

// After rupture (docs/model.md section 4): capillary and pressure forces hold the particle at
// its closest point, the contact-line law's dashpot on its normal velocity (so a polyhedron
// turns with its line).
void add_attached_row(const Model& m, ForceAssembly& a, const ParticleState& s, const Gap& gap,
                      const FilmState& film) {
  const Params& p = m.params;
  const Derived& d = m.derived;
  ContactRow row = ContactRow::at_point(gap.c, gap.n, s.x, gap.h_m, film);
  RowBuilder b(p, a, row, s.x);
  double alpha = film.alpha_rad, theta = p.contact_angle_rad, sigma = p.surface_tension_N_m;
  b.normal_at_point(Force::capillary, forces::capillary_N(d.R, sigma, alpha, theta));
  b.stiffness(Force::capillary, forces::capillary_stiffness_N_m(sigma, alpha, theta));
  // The contact line's centre lies on the interface sphere along n (exact for the sphere).
  double z_tpcl = (p.bubble_radius_m + d.h_crit) * gap.n.z();
  double H = p.bubble_radius_m - z_tpcl;
  b.normal_at_point(Force::pressure, forces::pressure_N(d.R, sigma, p.bubble_radius_m,
                                                         p.liquid_density_kg_m3, p.gravity_m_s2,
                                                         H, alpha));
  b.damping(Force::contact, m.contact_line_law->damping_N_s_m(p, d, alpha));
  a.rows.push_back(row);
}

}  // namespace

void RowBuilder::contact_spring_dashpot(double h_m, double eta_N_s_m) {
  if (h_m >= 0) return;
  normal_at_point(Force::contact, forces::contact_spring_N(p.contact_stiffness_N_m, h_m));
  stiffness(Force::contact, p.contact_stiffness_N_m);
  damping(Force::contact, eta_N_s_m);
}

std::unique_ptr<FilmWorkspace> FilmLaw::workspace(const Model&) const { return nullptr; }

ForceAssembly assemble_forces(const Model& m, const ParticleState& s,
                              const Eigen::Matrix3d& rotation, const Gap& gap,
                              const FilmState& film, FilmWorkspace* workspace) {
  ForceAssembly a;
  add_body_forces(a, m.params, m.derived, gap, film);
  if (film.attached)
    add_attached_row(m, a, s, gap, film);
  else
    m.film_law->add_rows({m, s, rotation, gap, film}, workspace, a);
  sum_rows(a);
  return a;
}

}  // namespace bubbledem
