#pragma once
// One trajectory advanced step by step by its caller: run_trajectory steps one; a swarm
// (run/swarm.hpp) steps many with one step size. It holds the State, the observers (the stage
// detector, the decimated samples) and the end rule of docs/model.md section 5.
#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/state.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "run/stage_detector.hpp"

namespace bubbledem {

// The sampling time after t_s (output.sample_interval_s, a swarm's series): the next whole
// multiple of the interval, so that a run sampled from a prefix keeps the same times.
inline double next_sample_time_s(double t_s, double interval_s) {
  return (std::floor(t_s / interval_s) + 1) * interval_s;
}

class TrajectoryRun {
 public:
  // m is kept by reference: it must outlive the run.
  TrajectoryRun(const Model& m, const RunSpec& spec, const SettledStart* start = nullptr);

  const Model& model() const { return *m_; }
  State& state() { return st_; }
  const State& state() const { return st_; }
  // After each step: the sample to the observers, then the end rule (re-evaluated every step:
  // a swarm's particle at rest can be set moving again).
  const std::optional<EndReason>& observe(const ProgressFn& progress = nullptr);
  // A step that threw: the run ends numerical at the last good state.
  void fail(const SimulationError& e);
  const std::optional<EndReason>& reason() const { return reason_; }
  const StageDetector& detector() const { return det_; }
  // The result, once there is an end reason (consumes the run).
  TrajectoryResult finish();

 private:
  const Model* m_;
  RunSpec spec_;
  std::chrono::steady_clock::time_point wall_start_;
  TrajectoryResult r_;
  StageDetector det_;
  State st_;
  Sample last_good_;
  double next_sample_ = 0, next_progress_ = 0.05;
  std::optional<EndReason> reason_;
};

}  // namespace bubbledem
