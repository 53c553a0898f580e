#pragma once
// What a study keeps of each finished case: a flat JSON record in display units (the unit in
// every key). Records are what the journal stores and what every output is written from, so
// a resumed study writes the same bytes as an uninterrupted one.
#include <nlohmann/json.hpp>

#include "bubbledem/run/collision_angle.hpp"
#include "bubbledem/run/critical.hpp"

namespace bubbledem::study {

// critical_offset_um, bracket_um, critical_angle_deg, capture_probability (the captured area
// fraction), capture_probability_outer ((R_c/R_b)^2), critical_induction_time_ms,
// verrelli_induction_time_ms, transitions_um, transitions (offset, bracket, phi and tau at
// each), monotonic, scan_step_um, speeds, event times, stages_seen, rotation_D_to_E_deg,
// trajectories, steps.
nlohmann::json critical_record(const CriticalResult& c);

// A run at a wanted collision angle (Figure 7): x0, phi, outcome, speeds at the events, the
// largest speed after C and where, the speed extrema between D and E, stage durations.
nlohmann::json collision_record(const OffsetForAngle& f, const TrajectoryResult& r);

// The record as the journal gives it back (JSON round trip: doubles survive exactly).
nlohmann::json round_trip(const nlohmann::json& record);

}  // namespace bubbledem::study
