#include "bubbledem/study/records.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bubbledem::study {
namespace {

constexpr double kRadToDeg = 180 / std::numbers::pi;

nlohmann::json ms_or_null(const std::optional<Sample>& s) {
  return s ? nlohmann::json(s->t_s * 1e3) : nlohmann::json(nullptr);
}
nlohmann::json speed_or_null(const std::optional<Sample>& s) {
  return s ? nlohmann::json(s->speed() * 1e3) : nlohmann::json(nullptr);
}

// docs/model.md section 5: stages 1..5 begin at A, B, C, D, E; count those whose start was seen.
int stages_seen(const Events& e) {
  return 1 + (e.B ? 1 : 0) + (e.C ? 1 : 0) + (e.D ? 1 : 0) + (e.E ? 1 : 0);
}

// How far the particle turned between film rupture and a stable TPCL (docs/model.md section 4:
// an edge or vertex that attaches first exerts a torque).
nlohmann::json rotation_D_to_E_deg(const Events& e) {
  if (!e.D || !e.E) return nullptr;
  return e.D->q.angularDistance(e.E->q) * kRadToDeg;
}

// Stage durations (ms): A-B, B-C, C-D, D-E, E-end.
nlohmann::json stage_durations_ms(const Events& e) {
  auto t = [](const std::optional<Sample>& s) { return s ? std::optional<double>(s->t_s) : std::nullopt; };
  const std::optional<double> bounds[] = {0.0, t(e.B), t(e.C), t(e.D), t(e.E), t(e.end)};
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < 5; ++i)
    out.push_back(bounds[i] && bounds[i + 1] ? nlohmann::json((*bounds[i + 1] - *bounds[i]) * 1e3)
                                             : nlohmann::json(nullptr));
  return out;
}

// Speeds at D, at each local extremum of the (sampled) speed between D and E, and at E.
nlohmann::json speed_extrema_D_to_E(const TrajectoryResult& r) {
  nlohmann::json out = nlohmann::json::array();
  const Events& e = r.events;
  if (!e.D || !e.E) return out;
  std::vector<double> v;
  for (const auto& s : r.samples)
    if (s.t_s >= e.D->t_s && s.t_s <= e.E->t_s) v.push_back(s.speed() * 1e3);
  for (size_t i = 0; i < v.size(); ++i) {
    bool end = i == 0 || i + 1 == v.size();
    if (end || (v[i] - v[i - 1]) * (v[i + 1] - v[i]) < 0) out.push_back(v[i]);
  }
  return out;
}

// The largest speed after C and the polar angle of the centre there.
std::pair<double, double> max_speed_after_C(const TrajectoryResult& r) {
  double best = 0, angle = 0;
  if (!r.events.C) return {best, angle};
  for (const auto& s : r.samples)
    if (s.t_s >= r.events.C->t_s && s.speed() > best) {
      best = s.speed();
      angle = std::acos(std::clamp(s.x.z() / s.x.norm(), -1.0, 1.0)) * kRadToDeg;
    }
  return {best * 1e3, angle};
}

nlohmann::json event_fields(const TrajectoryResult& r) {
  const Events& e = r.events;
  return {{"terminal_velocity_mm_s", r.terminal_velocity_m_s * 1e3},
          {"speed_at_collision_mm_s", speed_or_null(e.C)},
          {"speed_at_D_mm_s", speed_or_null(e.D)},
          {"speed_at_E_mm_s", speed_or_null(e.E)},
          {"t_B_ms", ms_or_null(e.B)},
          {"t_C_ms", ms_or_null(e.C)},
          {"t_D_ms", ms_or_null(e.D)},
          {"t_E_ms", ms_or_null(e.E)},
          {"stages_seen", stages_seen(e)},
          {"rotation_D_to_E_deg", rotation_D_to_E_deg(e)}};
}

nlohmann::json ms_or_null(const std::optional<double>& t_s) {
  return t_s ? nlohmann::json(*t_s * 1e3) : nlohmann::json(nullptr);
}

// Every boundary between captured and not captured offsets, inner to outer.
void transition_fields(nlohmann::json& j, const CriticalResult& c) {
  nlohmann::json offsets = nlohmann::json::array(), all = nlohmann::json::array();
  for (const auto& t : c.transitions) {
    offsets.push_back(t.offset_m * 1e6);
    all.push_back({{"offset_um", t.offset_m * 1e6},
                   {"bracket_um", {t.bracket_lo_m * 1e6, t.bracket_hi_m * 1e6}},
                   {"capture", t.capture_ends ? "ends" : "begins"},
                   {"collision_angle_deg", t.angle_deg},
                   {"induction_time_ms", ms_or_null(t.induction_time_s)}});
  }
  j["transitions_um"] = offsets;
  j["transitions"] = all;
  j["monotonic"] = c.monotonic ? nlohmann::json(*c.monotonic) : nlohmann::json(nullptr);
  j["scan_step_um"] = c.scan_step_m * 1e6;
}

}  // namespace

nlohmann::json critical_record(const CriticalResult& c) {
  nlohmann::json j = event_fields(c.at_critical);
  j["critical_offset_um"] = c.offset_m * 1e6;
  j["bracket_um"] = {c.bracket_lo_m * 1e6, c.bracket_hi_m * 1e6};
  j["outcome"] = c.outcome == CriticalOutcome::bracketed        ? "bracketed"
                 : c.outcome == CriticalOutcome::never_captured ? "never_captured"
                                                                : "always_captured";
  j["critical_angle_deg"] = c.angle_deg;
  j["capture_probability"] = c.capture_probability;
  j["capture_probability_outer"] = c.capture_probability_outer;
  j["critical_induction_time_ms"] = ms_or_null(c.induction_time_s);
  j["verrelli_induction_time_ms"] = c.verrelli_time_s * 1e3;
  transition_fields(j, c);
  j["trajectories"] = c.trajectories;
  j["steps"] = c.steps;
  return j;
}

nlohmann::json collision_record(const OffsetForAngle& f, const TrajectoryResult& r) {
  nlohmann::json j = event_fields(r);
  auto [vmax, vmax_angle] = max_speed_after_C(r);
  j["x0_um"] = f.x0_m * 1e6;
  j["collision_angle_deg"] = r.collision_angle_deg() ? nlohmann::json(*r.collision_angle_deg())
                                                     : nlohmann::json(nullptr);
  j["captured"] = r.captured;
  j["end_reason"] = r.end_reason;
  j["induction_time_ms"] =
      r.induction_time_s() ? nlohmann::json(*r.induction_time_s() * 1e3) : nlohmann::json(nullptr);
  j["max_speed_after_C_mm_s"] = vmax;
  j["max_speed_polar_angle_deg"] = vmax_angle;
  j["speed_extrema_D_to_E_mm_s"] = speed_extrema_D_to_E(r);
  j["stage_durations_ms"] = stage_durations_ms(r.events);
  j["trajectories"] = f.trajectories + 1;
  j["steps"] = r.steps;
  return j;
}

nlohmann::json round_trip(const nlohmann::json& record) {
  return nlohmann::json::parse(record.dump());
}

}  // namespace bubbledem::study
