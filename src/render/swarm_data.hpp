#pragma once
// A swarm directory as `bubbledem swarm` writes it, read back for rendering: every particle's
// rows of trajectories.csv, its shape and diameter from swarm.json and the bubble from
// experiment.toml (through the swarm experiment loader, as `swarm` reads it).
#include <string>
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/render/run_data.hpp"

namespace bubbledem::render {

struct SwarmParticle {
  int id = 0;
  RunData run;  // its samples, shape_name and diameter_m, its t_end_s; the base's bubble
};

struct SwarmData {
  std::string dir;
  Params base;                           // experiment.toml without [swarm]
  std::vector<SwarmParticle> particles;  // in swarm.json's order, each with >= 1 sample
  double t_first_s = 0, t_last_s = 0;    // the earliest first row, the latest last row
};

// True when DIR holds swarm.json and no summary.json (a simulate run directory wins).
bool is_swarm_dir(const std::string& dir);

// Reads DIR/swarm.json, DIR/experiment.toml and DIR/trajectories.csv. Throws InputError naming
// the file (and line and column) for a missing file, a header without a needed column, a
// non-numeric value, a particle id not in swarm.json, a particle without rows, times out of
// order, or a particle whose last row is not where swarm.json says it ended (a cut file).
SwarmData load_swarm(const std::string& dir);

// The particles present at t: those whose first row is at or before t and last row at or after.
std::vector<size_t> present_at(const SwarmData& swarm, double t_s);

}  // namespace bubbledem::render
