#pragma once
// What `simulate` writes: trajectory.csv, summary.json and experiment.toml (the resolved
// parameters, which repeat the run).
#include <nlohmann/json.hpp>
#include <string>

#include "bubbledem/physics/trajectory_result.hpp"

namespace bubbledem::io {

std::string trajectory_csv(const TrajectoryResult& r);
nlohmann::json trajectory_summary(const TrajectoryResult& r);
void write_run(const TrajectoryResult& r, const std::string& dir);

}  // namespace bubbledem::io
