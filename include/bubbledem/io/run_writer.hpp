#pragma once
// What `simulate` writes: trajectory.csv, summary.json and experiment.toml (the resolved
// parameters, which repeat the run).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bubbledem/physics/trajectory_result.hpp"

namespace bubbledem::io {

// One column of trajectory.csv: numbers (real: "%.10g" in the file; integer: stage;
// boolean: attached, 0 or 1) or text (event: "A", "B", "C+D", ... or "").
struct TrajectoryColumn {
  enum class Kind { real, integer, boolean, text };
  std::string name;
  Kind kind = Kind::real;
  std::vector<double> values;       // every kind but text, one per sample
  std::vector<std::string> labels;  // text, one per sample
};
// The columns of trajectory.csv in its order (a force's column only when the force is on).
std::vector<TrajectoryColumn> trajectory_columns(const TrajectoryResult& r);
std::string trajectory_csv(const TrajectoryResult& r);
nlohmann::json trajectory_summary(const TrajectoryResult& r);
void write_run(const TrajectoryResult& r, const std::string& dir);

}  // namespace bubbledem::io
