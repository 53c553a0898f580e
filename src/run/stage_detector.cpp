#include "run/stage_detector.hpp"

#include <cmath>

namespace bubbledem {

void StageDetector::observe(const Sample& s, double alpha_rate, bool ruptured_now) {
  if (!events_.B) {
    terminal_ = std::max(terminal_, s.speed());
    if (s.h_m < h_L_) events_.B = s;
  }
  // C: the slowest point between B and D; for a particle never attached, between B and the
  // first crossing of z = 0 (settled in finish()).
  if (events_.B && !events_.D) {
    if (!slowest_ || s.speed() < slowest_->speed()) slowest_ = s;
    if (s.x.z() < 0 && !crossed_equator_) crossed_equator_ = true, slowest_above_ = slowest_;
    if (ruptured_now) events_.C = slowest_;
  }
  if (ruptured_now) events_.D = s;
  if (events_.D && !events_.E) {
    bool stable = s.alpha_rad > 0 && std::abs(alpha_rate) < alpha_rate_;
    if (!stable)
      stable_from_.reset();
    else if (!stable_from_)
      stable_from_ = s;
    if (stable_from_ && s.t_s - stable_from_->t_s >= duration_) events_.E = stable_from_;
  }
}

void StageDetector::finish(const Sample& last) {
  if (events_.B && !events_.C) events_.C = crossed_equator_ ? slowest_above_ : slowest_;
  events_.end = last;
}

int StageDetector::current_stage() const {
  if (events_.E) return 5;
  if (events_.D) return 4;
  if (events_.C || crossed_equator_) return 3;
  if (events_.B) return 2;
  return 1;
}

int stage_at(const Events& e, double t) {
  if (e.E && t >= e.E->t_s) return 5;
  if (e.D && t >= e.D->t_s) return 4;
  if (e.C && t >= e.C->t_s) return 3;
  if (e.B && t >= e.B->t_s) return 2;
  return 1;
}

}  // namespace bubbledem
