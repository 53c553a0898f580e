#pragma once
// film.model = "surface": the film forces of the rounded hull from surface element
// integration (sei.hpp), in the form force_model needs: the three surface forces (world
// vectors through the bubble centre, their torque about the centre of mass), the
// lubrication radius R_eff for Taylor's law -6 pi mu R_eff^2 v_n (1/h_s - 1/h_L), and the
// stiffness |dF/dh| of the surface forces for the step controller.
// Beyond the lubrication range (h >= h_L) nothing is integrated: there the surface forces
// are below 1e-9 of the particle's weight.
#include <Eigen/Core>
#include <array>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/gap.hpp"
#include "bubbledem/physics/sei.hpp"
#include "bubbledem/physics/surface_geometry.hpp"

namespace bubbledem {

// What the simulation holds for the surface model: the shape's geometry and the pose.
struct SurfaceFilm {
  const SurfaceGeometry* geometry = nullptr;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // body -> world
};

struct SurfaceFilmForces {
  std::array<Eigen::Vector3d, 3> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero()};  // vdW, double layer, hydrophobic
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  double lubrication_radius_m = 0;
  double stiffness_N_m = 0;
};

SeiLaws sei_laws(const Params& p, const Derived& d);

SurfaceFilmForces surface_film_forces(const Params& p, const Derived& d, const SurfaceFilm& film,
                                      const Eigen::Vector3d& x, const Gap& gap);

}  // namespace bubbledem
