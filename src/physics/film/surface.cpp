// film.model = "surface" (docs/surface_model.md): the film forces by surface element
// integration over the hull rounded by r_e, lubrication by Reynolds' squeeze film at the actual
// gap. Two rows for a polyhedron: the squeeze film's resultant (its pressure centre and
// pressure-weighted direction, a damping only) and the closest point (the surface forces'
// stiffness, the contact spring-dashpot). The analytic sphere is one row (paper.hpp) with the
// squeeze film over its real gap.
#include "physics/film/surface.hpp"

#include <algorithm>

#include "bubbledem/physics/model.hpp"
#include "physics/squeeze_film.hpp"
#include "physics/surface_forces.hpp"
#include "physics/film/paper.hpp"
#include "physics/film/row_builder.hpp"
#include "physics/forces.hpp"

namespace bubbledem {
namespace {

struct SurfaceWorkspace final : FilmWorkspace {
  SeiCache cache;
};

class SphereSurfaceFilm final : public FilmLaw {
 public:
  const char* name() const override { return "surface"; }
  void add_rows(const FilmContext& c, FilmWorkspace*, ForceAssembly& a) const override {
    const Params& p = c.m.params;
    double h_s = std::max(c.gap.h_m, p.surface_force_cutoff_m);
    add_sphere_film_row(c, a, sphere_squeeze_radius_m(c.m.derived.R, p.bubble_radius_m, h_s));
  }
};

class PolyhedronSurfaceFilm final : public FilmLaw {
 public:
  PolyhedronSurfaceFilm(const Shape& shape, double edge_radius_m)
      : geometry_(make_surface_geometry(shape, edge_radius_m)) {}
  const char* name() const override { return "surface"; }
  double collision_margin_m(const Params& p) const override { return p.edge_radius_m; }
  std::unique_ptr<FilmWorkspace> workspace(const Model& m) const override {
    auto w = std::make_unique<SurfaceWorkspace>();
    w->cache.extent_m = m.circumscribed_radius_m() + m.params.edge_radius_m;
    w->cache.gap_fraction = m.params.film_reuse_fraction;
    return w;
  }
  void add_rows(const FilmContext& c, FilmWorkspace* w, ForceAssembly& a) const override;

 private:
  SurfaceGeometry geometry_;
};

void PolyhedronSurfaceFilm::add_rows(const FilmContext& c, FilmWorkspace* w,
                                     ForceAssembly& a) const {
  const Params& p = c.m.params;
  const Derived& d = c.m.derived;
  const double h = c.gap.h_m, h_s = std::max(h, p.surface_force_cutoff_m);
  SeiCache* cache = w ? &static_cast<SurfaceWorkspace*>(w)->cache : nullptr;
  SurfaceFilmForces f =
      surface_film_forces(p, d, SurfaceFilm{&geometry_, c.rotation}, cache, c.s.x, c.gap);
  ContactRow film =
      ContactRow::at_point(f.pressure_centre, f.pressure_direction, c.s.x, h, c.film);
  film.tracks_gap = false;
  film.radius_m = f.lubrication_radius_m;
  RowBuilder(p, a, film, c.s.x)
      .damping(Force::lubrication,
               d.lubrication_factor * forces::lubrication_coefficient_N_s_m(
                                          p.viscosity_Pa_s, f.lubrication_radius_m, h, h_s, d.h_L));
  a.rows.push_back(film);
  ContactRow row = ContactRow::at_point(c.gap.c, c.gap.n, c.s.x, h, c.film);
  RowBuilder b(p, a, row, c.s.x);
  const Force laws[3] = {Force::van_der_waals, Force::double_layer, Force::hydrophobic};
  // Every element force passes through the bubble centre: torque -x x F for each law.
  for (int l = 0; l < 3; ++l) b.through_bubble_centre(laws[l], f.force[l], -c.s.x.cross(f.force[l]));
  row.surface_stiffness_N_m = f.stiffness_N_m;
  b.contact_spring_dashpot(h, d.eta_N_s_m);
  a.rows.push_back(row);
}

}  // namespace

std::shared_ptr<const FilmLaw> make_surface_film(const Shape& shape, double edge_radius_m) {
  if (shape.is_sphere) return std::make_shared<const SphereSurfaceFilm>();
  return std::make_shared<const PolyhedronSurfaceFilm>(shape, edge_radius_m);
}

}  // namespace bubbledem
