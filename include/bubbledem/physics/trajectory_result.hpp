#pragma once
// What one trajectory gives: its samples (the state after a step, decimated), the event
// times (docs/model.md section 5) and the outcome. Plain data: run/ produces it, io/ writes it.
#include <Eigen/Geometry>
#include <array>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "bubbledem/params.hpp"

namespace bubbledem {

struct Sample {
  double t_s = 0;
  Eigen::Vector3d x, v, omega;
  Eigen::Quaterniond q;
  double h_m = 0, alpha_rad = 0;
  bool attached = false;
  int stage = 1;  // docs/model.md section 5, assigned once the events are known
  std::array<double, kForceCount> normal_N{};
  double speed() const { return v.norm(); }
};

// Event times (docs/model.md section 5); A is the release at t = 0.
struct Events {
  std::optional<Sample> B, C, D, E, end;
};

// The events in time order, by the names trajectory.csv's event column and summary.json's
// t_<name>_s give them.
struct EventInfo {
  const char* name;
  std::optional<Sample> Events::*sample;
};

inline constexpr EventInfo kEvents[] = {
    {"B", &Events::B}, {"C", &Events::C},     {"D", &Events::D},
    {"E", &Events::E}, {"end", &Events::end}};

// How a run ended: docs/model.md section 5, "end", and the early stops of run.stop_at and of a
// collision gap. kEndReasons gives each its text, the one summary.json, journals, tables and
// Python show.
enum class EndReason {
  rest,         // attached, at rest, after E
  passed,       // below the bubble, not attached
  rose,         // above the release height: lighter than the liquid
  time_limit,   // run.max_time_s
  step_limit,   // run.max_steps
  stable_tpcl,  // run.stop_at = "E": attached, E reached
  rupture,      // run.stop_at = "D": the film ruptured
  numerical,    // a step failed (TrajectoryResult::error says how)
  collided,     // within RunSpec::collision_gap_m
  count
};

struct EndReasonInfo {
  EndReason reason;
  const char* name;
};

inline constexpr EndReasonInfo kEndReasons[] = {
    {EndReason::rest, "rest"},
    {EndReason::passed, "passed"},
    {EndReason::rose, "rose"},
    {EndReason::time_limit, "time_limit"},
    {EndReason::step_limit, "step_limit"},
    {EndReason::stable_tpcl, "E"},
    {EndReason::rupture, "D"},
    {EndReason::numerical, "numerical"},
    {EndReason::collided, "collided"},
};
static_assert(std::size(kEndReasons) == static_cast<size_t>(EndReason::count),
              "kEndReasons: one row per EndReason");
static_assert([] {
  for (size_t i = 0; i < std::size(kEndReasons); ++i)
    if (kEndReasons[i].reason != static_cast<EndReason>(i)) return false;
  return true;
}(), "kEndReasons: in the order of EndReason");

constexpr const char* end_reason_name(EndReason r) {
  return kEndReasons[static_cast<size_t>(r)].name;
}
// The reason whose name is `name` (as a journal gives it back); empty for another text.
constexpr std::optional<EndReason> end_reason_named(std::string_view name) {
  for (const auto& e : kEndReasons)
    if (name == e.name) return e.reason;
  return std::nullopt;
}

struct TrajectoryResult {
  Params params;  // fully resolved (chemistry filled in)
  std::string shape_name;
  double equivalent_radius_m = 0;
  std::vector<Sample> samples;  // decimated, plus one row at every event, in time order
  Events events;
  bool captured = false;
  EndReason end_reason{};  // set when the run ends
  std::string error;       // end_reason numerical: what failed, at which step and time
  double terminal_velocity_m_s = 0;  // the largest speed before B
  double max_speed_m_s = 0;          // the largest speed over the whole run
  long steps = 0;
  double wall_time_s = 0;

  std::optional<double> collision_angle_deg() const;  // at C
  std::optional<double> induction_time_s() const;     // t_E - t_C
};

}  // namespace bubbledem
