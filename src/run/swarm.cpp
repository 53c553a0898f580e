// The swarm's loop (run/swarm.hpp, docs/swarm.md): one global step for all particles.
#include "bubbledem/run/swarm.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "bubbledem/geometry/projected_area.hpp"
#include "bubbledem/physics/step.hpp"
#include "run/swarm_members.hpp"
#include "run/swarm_pairs.hpp"
#include "run/trajectory_run.hpp"

namespace bubbledem {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Particle {
  SwarmMember member;
  std::unique_ptr<TrajectoryRun> run;
  StepWork work;
  bool active = true;  // still stepped
  std::optional<TrajectoryResult> result;
  int detachments = 0;
  double residual_force_N = 0;  // m |v' - v| / dt over the last step
};

bool leaves_the_swarm(EndReason reason) {
  return reason == EndReason::passed || reason == EndReason::rose ||
         reason == EndReason::numerical;
}

class Swarm {
 public:
  Swarm(const Params& base, const SwarmSettings& s);
  bool done() const;
  void step();
  void record_row();
  double time_s() const { return t_s_; }
  const SwarmSeriesRow& last_row() const { return r_.series.back(); }
  SwarmResult finish(std::chrono::steady_clock::time_point start);

 private:
  double pair_terms();
  void advance_springs(double dt_s);
  double step_size(double pair_limit_s) const;
  void solve_all(double dt_s);
  double redo_step_s(double dt_s);
  void end_all();
  void leave(Particle& p);
  template <class F>
  void for_active(F&& f);

  Params base_;
  SwarmSettings s_;
  std::vector<Particle> ps_;
  std::unique_ptr<PairFinder> finder_;
  PairQueries queries_;
  std::vector<std::pair<int, int>> pairs_;  // this step's candidates
  struct Spring {
    int i, j;
    PairState* state;  // in queries_, whose nodes stay put until the next step's keep_only
  };
  std::vector<Spring> springs_;  // this step's pairs whose tangential spring acts
  SwarmResult r_;
  double t_s_ = 0, next_row_s_ = 0;
  int pairs_in_range_ = 0, contacts_ = 0, detachments_ = 0;
};

Swarm::Swarm(const Params& base, const SwarmSettings& s) : base_(base), s_(s) {
  std::vector<SwarmMember> ms = build_swarm_members(base, s);
  std::vector<double> reach;
  ps_.resize(ms.size());
  for (size_t i = 0; i < ms.size(); ++i) {
    Particle& p = ps_[i];
    p.member = std::move(ms[i]);
    reach.push_back(p.member.reach_m);
    RunSpec spec = run_spec(p.member.model.params);
    spec.z0_m = p.member.release_m.z();
    spec.v0_m_s = p.member.velocity_m_s;
    p.run = std::make_unique<TrajectoryRun>(p.member.model, spec);  // ps_ is not resized again
  }
  finder_ = std::make_unique<PairFinder>(reach);
  r_.base = base;
  r_.settings = s;
  record_row();
}

template <class F>
void Swarm::for_active(F&& f) {
  for (Particle& p : ps_)
    if (p.active) {
      try {
        f(p);
      } catch (const SimulationError& e) {
        p.run->fail(e);
        leave(p);
      }
    }
}

void Swarm::leave(Particle& p) {
  p.active = false;
  finder_->remove(static_cast<int>(&p - ps_.data()));
  p.result = p.run->finish();
}

bool Swarm::done() const {
  for (const Particle& p : ps_)
    if (p.active && !p.run->reason()) return false;
  return true;
}

// Every candidate pair's terms into both particles' steps; the smallest pair step limit.
double Swarm::pair_terms() {
  std::vector<Eigen::Vector3d> x;
  for (const Particle& p : ps_) x.push_back(p.run->state().particle().x);
  pairs_ = finder_->candidates(x);
  queries_.keep_only(pairs_);
  double limit = kInfinity;
  pairs_in_range_ = contacts_ = 0;
  springs_.clear();
  for (auto [i, j] : pairs_) {
    Particle &a = ps_[i], &b = ps_[j];
    if (!a.active || !b.active) continue;
    PairState& state = queries_[{i, j}];
    PairOutcome o = add_pair_terms(s_.pair, state, {&a.member.model, &a.run->state(), &a.work},
                                   {&b.member.model, &b.run->state(), &b.work});
    if (state.spring_on) springs_.push_back({i, j, &state});
    ++r_.pair_checks;
    pairs_in_range_ += o.in_range;
    contacts_ += o.in_contact;
    r_.max_overlap_fraction = std::max(r_.max_overlap_fraction, o.overlap_fraction);
    limit = std::min(limit, o.step_limit_s);
  }
  return limit;
}

// The tangential springs that acted in this step, by the step's new velocities.
void Swarm::advance_springs(double dt_s) {
  for (const Spring& sp : springs_)
    if (ps_[sp.i].active && ps_[sp.j].active)
      advance_pair_spring(*sp.state, ps_[sp.i].work.u_new, ps_[sp.j].work.u_new, dt_s);
}

// The smallest step any particle wants (each floored as its own step would be) and, adaptive,
// the pairs' limit (floored at numerics.min_dt_s). A fixed step ignores the pairs' limits.
double Swarm::step_size(double pair_limit_s) const {
  double dt = kInfinity;
  for (const Particle& p : ps_)
    if (p.active) dt = std::min(dt, floored_step_s(p.member.model, p.work.wanted_s));
  if (base_.mode == StepMode::adaptive) dt = std::min(dt, std::max(pair_limit_s, base_.min_dt_s));
  return dt;
}

void Swarm::solve_all(double dt_s) {
  for_active([&](Particle& p) { solve_step(p.member.model, p.run->state(), p.work, dt_s); });
}

// step() redoes a step its end velocity does not allow; here any particle's redo redoes all.
double Swarm::redo_step_s(double dt_s) {
  double redo = dt_s;
  for (Particle& p : ps_) {
    if (!p.active) continue;
    const double allowed = allowed_step_s(p.member.model, p.run->state(), p.work);
    if (!step_needs_redo(p.member.model, p.run->state(), allowed)) continue;
    p.work.wanted_s = allowed;
    redo = std::min(redo, floored_step_s(p.member.model, allowed));
  }
  return redo;
}

// After the step: a particle knocked off the bubble (attached, its gap past the lubrication
// range) is detached; then the observers and the end rule.
void Swarm::end_all() {
  for_active([&](Particle& p) {
    p.residual_force_N = p.member.model.derived.mass_kg *
                         (p.work.u_new - p.work.u).head<3>().norm() / p.run->state().dt_s;
    end_step(p.member.model, p.run->state(), p.work);
    State& st = p.run->state();
    if (st.film.attached && st.gap.h_m > p.member.model.derived.h_L) {
      st.film = FilmState{};
      ++p.detachments;
      ++detachments_;
    }
    r_.particle_steps += 1;
    const auto& reason = p.run->observe();
    if (reason && leaves_the_swarm(*reason)) leave(p);
  });
}

void Swarm::step() {
  for_active([&](Particle& p) { p.work = begin_step(p.member.model, p.run->state()); });
  const double dt = solve_with_redos(
      step_size(pair_terms()), [&](double dt_s) { solve_all(dt_s); },
      [&](double dt_s) { return redo_step_s(dt_s); });
  advance_springs(dt);
  end_all();
  ++r_.steps;
  for (const Particle& p : ps_)
    if (p.active) t_s_ = p.run->state().t_s;
  if (t_s_ >= next_row_s_) record_row();
}

void Swarm::record_row() {
  SwarmSeriesRow row;
  row.t_s = t_s_;
  const double R_b = base_.bubble_radius_m;
  for (const Particle& p : ps_) {
    if (!p.active) continue;
    ++row.active;
    const State& st = p.run->state();
    if (!st.film.attached) continue;
    ++row.captured;
    const Eigen::Vector3d x = st.particle().x, n_body = st.rotation().transpose() * x.normalized();
    row.coverage_fraction += geometry::projected_area_m2(*p.member.shape, n_body) *
                             (R_b * R_b / x.squaredNorm()) / (4 * std::numbers::pi * R_b * R_b);
  }
  row.captured_fraction = static_cast<double>(row.captured) / ps_.size();
  row.detachments = detachments_;
  row.pairs_in_range = pairs_in_range_;
  row.contacts = contacts_;
  r_.series.push_back(row);
  next_row_s_ = next_sample_time_s(t_s_, s_.sample_interval_s);
}

SwarmResult Swarm::finish(std::chrono::steady_clock::time_point start) {
  if (r_.series.back().t_s != t_s_) record_row();
  for (size_t i = 0; i < ps_.size(); ++i) {
    Particle& p = ps_[i];
    if (!p.result) p.result = p.run->finish();
    r_.particles.push_back({static_cast<int>(i), *p.member.shape, std::move(*p.result), p.detachments,
                            p.residual_force_N});
  }
  r_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return std::move(r_);
}

}  // namespace

SwarmResult run_swarm(const Params& base, const SwarmSettings& s, const SwarmProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  Swarm swarm(base, s);
  double next_progress = 0;
  while (!swarm.done()) {
    swarm.step();
    if (progress && swarm.time_s() >= next_progress) {
      const SwarmSeriesRow& row = swarm.last_row();
      progress(swarm.time_s(), row.captured, row.active);
      next_progress += 0.01 * base.max_time_s;
    }
  }
  return swarm.finish(start);
}

}  // namespace bubbledem
