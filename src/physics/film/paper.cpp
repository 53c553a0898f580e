// film.model = "paper" (docs/model.md section 3): the sphere's laws with R* at the closest
// point, one row. Also the surface law's analytic sphere's row (surface.cpp), without a
// squeeze film (lubrication radius 0): its hydrodynamics is the exact Stokes resistance.
#include "physics/film/paper.hpp"

#include <algorithm>
#include <cmath>

#include "bubbledem/physics/model.hpp"
#include "physics/film/row_builder.hpp"
#include "physics/forces.hpp"

namespace bubbledem {

void add_sphere_film_row(const FilmContext& c, const SphereContact& k, ForceAssembly& a,
                         double lubrication_radius_m, double along_reference, bool sums_normals) {
  const Params& p = c.m.params;
  const Derived& d = c.m.derived;
  const double h = k.h_m, h_s = std::max(h, p.surface_force_cutoff_m);
  // Built in place at the end of the rows (a clump appends hundreds a step).
  ContactRow& row = a.rows.emplace_back(ContactRow::at_point(k.point, k.normal, c.s.x, h, c.film));
  row.radius_m = lubrication_radius_m;
  row.along_reference = along_reference;
  RowBuilder b(p, a, row, c.s.x);
  b.sums_normals = sums_normals;
  b.damping(Force::lubrication,
            d.lubrication_factor * forces::lubrication_coefficient_N_s_m(
                                       p.viscosity_Pa_s, lubrication_radius_m, h, h_s, d.h_L));
  double vdw = forces::van_der_waals_N(d.A_J, k.R_star_m, h_s);
  double edl = forces::double_layer_N(p.relative_permittivity, k.R_star_m, d.kappa_1_m, d.psi_p_V,
                                      d.psi_b_V, h_s);
  double hyd = forces::hydrophobic_N(d.K_J, k.R_star_m, h_s);
  b.normal_at_point(Force::van_der_waals, vdw);
  b.normal_at_point(Force::double_layer, edl);
  b.normal_at_point(Force::hydrophobic, hyd);
  // |dF/dh|: 2F/h for the inverse-square laws (exact); 2 kappa F for the double layer, whose
  // |dF/dh| is about kappa F (a margin of 2).
  if (h > p.surface_force_cutoff_m)
    row.surface_stiffness_N_m = (p.on(Force::van_der_waals) ? 2 * std::abs(vdw) / h : 0) +
                                (p.on(Force::hydrophobic) ? 2 * std::abs(hyd) / h : 0) +
                                (p.on(Force::double_layer) ? 2 * d.kappa_1_m * std::abs(edl) : 0);
  b.contact_spring_dashpot(h, d.eta_N_s_m);
}

void add_sphere_film_row(const FilmContext& c, ForceAssembly& a, double lubrication_radius_m) {
  add_sphere_film_row(c, {c.gap.c, c.gap.n, c.gap.h_m, c.m.derived.R_star}, a,
                      lubrication_radius_m);
}

namespace {

class PaperFilm final : public FilmLaw {
 public:
  const char* name() const override { return "paper"; }
  void add_rows(const FilmContext& c, FilmWorkspace*, ForceAssembly& a) const override {
    add_sphere_film_row(c, a, c.m.derived.R_star);
  }
};

}  // namespace

std::shared_ptr<const FilmLaw> make_paper_film() { return std::make_shared<const PaperFilm>(); }

}  // namespace bubbledem
