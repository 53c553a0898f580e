#pragma once
// film.model = "surface": the film forces of the rounded hull from surface element
// integration (sei.hpp), in the form force_model needs: the three surface forces (world
// vectors through the bubble centre, their torque about the centre of mass), the squeeze
// film's R_eff at the actual gap and its pressure centre (squeeze_film.hpp) for Reynolds'
// -6 pi mu R_eff^2 v_n (1/h_s - 1/h_L), and the stiffness |dF/dh| of the surface forces for
// the step controller. Beyond the lubrication range (h >= h_L) nothing is integrated: there
// the surface forces are below 1e-9 of the particle's weight.
#include <Eigen/Core>
#include <array>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/gap.hpp"
#include "physics/sei.hpp"
#include "physics/surface_geometry.hpp"

namespace bubbledem {

// One integration at the gap h_ref, reused while the particle's pose relative to the bubble
// holds (film.reuse_fraction f): its gap within f h_ref of h_ref, and its turn relative to a
// frame following its direction from the bubble centre below f h / lever (the local gaps
// within the zone of radius lever = 2 sqrt(extent h) then move by at most f h). A reuse is
// turned with that direction; the surface forces are carried from h_ref to h by Derjaguin's
// gap dependence, F(h) = F(h_ref) E(h) / E(h_ref) for each law (each double-layer term apart),
// exact for any paraboloidal gap; the squeeze film is summed again from the stored nodes with
// each node's gap moved by (h - h_ref) n.m (the particle moved along n), i.e. at the actual
// gap. f = 0 integrates afresh at every step.
//
// The squeeze film reaches the whole facing surface (local gaps up to h + h_L), far beyond the
// surface forces' range. Its far nodes (gaps from the split, 40 h at the time, on) are kept
// apart and reused longer: while the gap stays within f of the split and the particle's
// relative turn moves them by less than 10 f of the split (turn x extent); the split is
// renewed when the gap leaves [split / 160, split / 10]. Near integrations (every fresh one in
// between) end at the split or the forces' ranges.
struct SeiCache {
  double gap_fraction = 0.02;
  double extent_m = 0;  // the rounded hull's largest distance from its centre of mass
  bool valid = false;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // of the centre from the bubble centre
  SeiResult result;  // at the gap result.h0_m, its film below the split
  struct Far {
    bool valid = false;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
    double h_ref_m = 0, split_m = 0, h_film_m = 0;  // h_film: the nodes' reach
    std::vector<FilmNode> nodes;
  } far;
  long reused = 0, integrated = 0, far_integrated = 0;
};

// The surface model's particle: the shape's geometry (the Model's) and its pose.
struct SurfaceFilm {
  const SurfaceGeometry* geometry = nullptr;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body -> world
};

struct SurfaceFilmForces {
  std::array<Eigen::Vector3d, 3> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero()};  // vdW, double layer, hydrophobic
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double lubrication_radius_m = 0;
  // The squeeze film's pressure centre: the point (R_b + h) m_c on the line from the bubble
  // centre along the pressure-weighted direction m_c of the film (world).
  Eigen::Vector3d pressure_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d pressure_direction = Eigen::Vector3d::UnitZ();
  double stiffness_N_m = 0;
};

SeiLaws sei_laws(const Params& p, const Derived& d);

// With a cache (the trajectory's, in its State) an integration is reused as above; without
// one, every call integrates afresh.
SurfaceFilmForces surface_film_forces(const Params& p, const Derived& d, const SurfaceFilm& film,
                                      SeiCache* cache, const Eigen::Vector3d& x, const Gap& gap);

}  // namespace bubbledem
