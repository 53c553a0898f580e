#pragma once
// ParaView files for a trajectory: the particle as a time series of VTK XML polydata (.vtp,
// ASCII) indexed by a .pvd collection, and the bubble as a sphere beside it. Coordinates in
// metres, times in seconds.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "bubbledem/physics/trajectory_result.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem::io {

struct PolyData {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Eigen::Vector3d> velocity_m_s;  // per point; empty: none written
  double time_s = 0;
};

// One VTK XML PolyData document (VTKFile type="PolyData" version="1.0").
std::string polydata_xml(const PolyData& pd);
// A ParaView collection: one DataSet per (time, file).
std::string pvd_xml(const std::vector<std::pair<double, std::string>>& series);

// The samples to write: the first, the last, every event, and otherwise at least
// `interval_s` apart (0: every sample).
std::vector<size_t> vtk_sample_indices(const TrajectoryResult& r, double interval_s);

// Writes DIR/particle_NNNNN.vtp, DIR/particle.pvd and DIR/bubble.vtp, through a staging
// directory renamed into place (an old DIR is replaced). Returns the number of particle files.
size_t write_vtk_series(const TrajectoryResult& r, const Shape& shape, const std::string& dir,
                        double interval_s);

}  // namespace bubbledem::io
