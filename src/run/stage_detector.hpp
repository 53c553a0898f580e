#pragma once
// Watches the stream of samples and finds the events B, C, D, E of docs/model.md section 5.
#include "bubbledem/run/trajectory.hpp"

namespace bubbledem {

class StageDetector {
 public:
  StageDetector(double h_L, double stable_alpha_rate, double stable_duration)
      : h_L_(h_L), alpha_rate_(stable_alpha_rate), duration_(stable_duration) {}

  // One sample per time step; alpha_rate is d alpha / dt over that step.
  void observe(const Sample& s, double alpha_rate, bool ruptured_now);
  void finish(const Sample& last);
  void seed_terminal_speed(double v) { terminal_ = std::max(terminal_, v); }

  const Events& events() const { return events_; }
  double terminal_speed() const { return terminal_; }
  int current_stage() const;

 private:
  double h_L_, alpha_rate_, duration_;
  Events events_;
  std::optional<Sample> slowest_, slowest_above_, stable_from_;
  bool crossed_equator_ = false;
  double terminal_ = 0;
};

// Stage of a sample at time t given the events (1 A-B, 2 B-C, 3 C-D, 4 D-E, 5 E-end).
int stage_at(const Events& e, double t_s);

}  // namespace bubbledem
