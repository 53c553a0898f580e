// One step's forces: body forces, then the film law's rows or its attached rows (film_law.hpp),
// and the law's defaults: the closest point's contact and film, the attached row, the drag.
#include "bubbledem/physics/model.hpp"
#include "physics/film/film_law.hpp"
#include "physics/film/row_builder.hpp"
#include "physics/forces.hpp"
#include "physics/gap_query.hpp"

namespace bubbledem {
namespace {

void at_centre(const Params& p, ForceAssembly& a, const Gap& gap, Force f,
               const Eigen::Vector3d& force) {
  if (!p.on(f)) return;
  a.F.head<3>() += force;
  a.normal_N[static_cast<int>(f)] = force.dot(gap.n);
}

void add_body_forces(ForceAssembly& a, const FilmContext& c) {
  const Model& m = c.m;
  const Gap& gap = c.gap;
  const Params& p = m.params;
  const Derived& d = m.derived;
  double g = p.gravity_m_s2;
  at_centre(p, a, gap, Force::gravity,
            {0, 0, forces::gravity_z_N(d.R, p.particle_density_kg_m3, g)});
  at_centre(p, a, gap, Force::buoyancy,
            {0, 0, forces::buoyancy_z_N(d.R, p.liquid_density_kg_m3, g, c.film.alpha_rad)});
  if (p.on(Force::drag)) m.film_law->add_drag(c, a);
}

}  // namespace

// After rupture (docs/model.md section 4): capillary and pressure forces hold the particle at
// the contact, the contact-line law's dashpot on its normal velocity (so a polyhedron turns
// with its line).
void add_attached_row(const FilmContext& c, const Eigen::Vector3d& point,
                      const Eigen::Vector3d& normal, double h_m, double radius_m,
                      const FilmState& film, ForceAssembly& a, double along_reference,
                      bool sums_normals) {
  const Params& p = c.m.params;
  const Derived& d = c.m.derived;
  ContactRow& row = a.rows.emplace_back(ContactRow::at_point(point, normal, c.s.x, h_m, film));
  row.along_reference = along_reference;
  RowBuilder b(p, a, row, c.s.x);
  b.sums_normals = sums_normals;
  double alpha = film.alpha_rad, theta = p.contact_angle_rad, sigma = p.surface_tension_N_m;
  b.normal_at_point(Force::capillary, forces::capillary_N(radius_m, sigma, alpha, theta));
  b.stiffness(Force::capillary, forces::capillary_stiffness_N_m(sigma, alpha, theta));
  // The contact line's centre lies on the interface sphere along n (exact for the sphere).
  double z_tpcl = (p.bubble_radius_m + d.h_crit) * normal.z();
  double H = p.bubble_radius_m - z_tpcl;
  b.normal_at_point(Force::pressure, forces::pressure_N(radius_m, sigma, p.bubble_radius_m,
                                                         p.liquid_density_kg_m3, p.gravity_m_s2,
                                                         H, alpha));
  b.damping(Force::contact, c.m.contact_line_law->damping_N_s_m(p, d, radius_m, alpha));
}

void RowBuilder::contact_spring_dashpot(double h_m, double eta_N_s_m) {
  if (h_m >= 0) return;
  normal_at_point(Force::contact, forces::contact_spring_N(p.contact_stiffness_N_m, h_m));
  stiffness(Force::contact, p.contact_stiffness_N_m);
  damping(Force::contact, eta_N_s_m);
}

std::unique_ptr<FilmWorkspace> FilmLaw::workspace(const Model&) const { return nullptr; }

void FilmLaw::add_attached_rows(const FilmContext& c, FilmWorkspace*, ForceAssembly& a) const {
  add_attached_row(c, c.gap.c, c.gap.n, c.gap.h_m, c.m.derived.R, c.film, a);
}

void FilmLaw::measure_contact(const Model& m, State& s) const {
  const Derived& d = m.derived;
  s.gap = (*s.gap_query)(s.pose);
  s.ruptured_this_step = false;
  if (!s.film.attached && s.gap.h_m <= d.h_crit) s.film.attached = s.ruptured_this_step = true;
  double alpha_old = s.film.alpha_rad;
  s.film.alpha_rad = s.film.attached ? forces::central_angle_rad(d.h_crit - s.gap.h_m, d.R) : 0;
  s.alpha_rate_rad_s = s.dt_s > 0 ? (s.film.alpha_rad - alpha_old) / s.dt_s : 0;
}

void FilmLaw::add_drag(const FilmContext& c, ForceAssembly& a) const {
  const Model& m = c.m;
  const Params& p = m.params;
  Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  a.C_drag.topLeftCorner<3, 3>() =
      forces::stokes_drag_coefficient_N_s_m(p.viscosity_Pa_s, m.derived.R) * I;
  a.C_drag.bottomRightCorner<3, 3>() =
      forces::rotational_drag_coefficient_N_m_s(p.viscosity_Pa_s, m.derived.R) * I;
}

void FilmLaw::midpoint_lubrication(const Model& m, ForceAssembly& a, const Vec6& u,
                                   double dt) const {
  use_midpoint_gap(a, m.params, m.derived, u, dt);
}

ForceAssembly assemble_forces(const Model& m, const ParticleState& s,
                              const Eigen::Matrix3d& rotation, const Gap& gap,
                              const FilmState& film, FilmWorkspace* workspace) {
  ForceAssembly a;
  const FilmContext c{m, s, rotation, gap, film};
  add_body_forces(a, c);
  if (film.attached)
    m.film_law->add_attached_rows(c, workspace, a);
  else
    m.film_law->add_rows(c, workspace, a);
  sum_rows(a);
  return a;
}

}  // namespace bubbledem
