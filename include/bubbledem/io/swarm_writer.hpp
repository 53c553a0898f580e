#pragma once
// What a swarm run writes (docs/swarm.md): swarm.json (every particle's summary as simulate's
// summary.json has it, the capture and coverage time series, the cost), trajectories.csv
// (simulate's trajectory.csv for every particle, long format), series.csv and
// experiment.toml (the base experiment and a [swarm] table that repeat the run); and, on
// request, a ParaView series of the whole swarm.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bubbledem/io/run_writer.hpp"
#include "bubbledem/physics/swarm_result.hpp"

namespace bubbledem::io {

// The [swarm] settings with units in the key names: count, seed, positions_um (null when
// the cloud is drawn), cloud_radius_um, cloud_height_um, shapes, diameters_um,
// densities_kg_m3, diameter_range_um ([min, max] or null), pair {contact_model, ...},
// sample_interval_s.
nlohmann::json swarm_settings_json(const SwarmSettings& s);
// The [swarm] table of experiment.toml (the pair's keys in it directly; positions_um and
// diameter_range_um only when given, the per-particle lists only when not empty).
std::string swarm_settings_toml(const SwarmSettings& s);

nlohmann::json swarm_summary(const SwarmResult& r);  // swarm.json
// trajectories.csv: "particle" and then simulate's trajectory.csv columns, the rows of
// particle 0, then 1, ... Throws std::logic_error if the particles' column sets differ.
std::string swarm_trajectories_csv(const SwarmResult& r);
std::string swarm_series_csv(const SwarmResult& r);  // series.csv
// series.csv's columns in its order: t_s, captured, captured_fraction, coverage_fraction,
// detachments, active, pairs_in_range, contacts (the counts of kind integer).
std::vector<TrajectoryColumn> swarm_series_columns(const SwarmResult& r);

// Writes DIR/swarm.json, DIR/trajectories.csv, DIR/series.csv and DIR/experiment.toml, each
// through write_file_atomic (everything is formatted before the first file is written).
void write_swarm(const SwarmResult& r, const std::string& dir);

// Writes DIR/swarm.pvd, DIR/swarm_NNNNN.vtp (one per output time: every particle still
// running then, its hull posed by its sample, as a Piece with the cell data particle_id and
// attached) and DIR/bubble.vtp, through a staging directory renamed into place: DIR is
// replaced, so give it a directory of its own (OUT/vtk; a DIR holding swarm.json is refused
// with InputError). Output times: the shared sample times (event rows skipped), the first,
// the last, and otherwise at least `interval_s` apart (0: every one). Returns the number of
// .vtp time files.
size_t write_swarm_vtk(const SwarmResult& r, const std::string& dir, double interval_s);

}  // namespace bubbledem::io
