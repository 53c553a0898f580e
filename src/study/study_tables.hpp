#pragma once
// The study's tables: study.csv (one row per case) and summary.csv (per shape and angle,
// mean and standard deviation over the postures), written from the case records.
#include <string>
#include <vector>

#include "study/records.hpp"
#include "bubbledem/study/study.hpp"

namespace bubbledem::study {

struct Stat {
  double mean = 0, std = 0;  // std: sample standard deviation (n - 1), 0 for one value
  int n = 0;
};
Stat stat_of(const std::vector<double>& v);

// One group of cases sharing every axis value except the posture.
struct Group {
  std::vector<std::string> labels;  // per axis, posture ""
  int shape = 0;
  double theta_deg = 0;
  Stat angle_deg, capture_percent, induction_ms, verrelli_ms, offset_um, rotation_deg;
  Stat capture_outer_percent;   // (R_c/R_b)^2; capture_percent is the captured area fraction
  int min_stages_seen = 0;
  int monotonic_checked = 0;    // postures scanned (critical.scan_step_um > 0)
  int non_monotonic = 0;        // postures whose capture is not exactly [0, R_c]
  double max_capture_gap_percent = 0;  // largest |capture - capture_outer| over the postures
};
std::vector<Group> group_cases(const Study& s, const std::vector<Case>& cases,
                               const std::vector<CaseRecord>& records);

std::string study_csv(const Study& s, const std::vector<Case>& cases,
                      const std::vector<CaseRecord>& records);
std::string summary_csv(const Study& s, const std::vector<Group>& groups);
// A group's name in the report: "irregular-d / surface", its shape and the values of the
// further axes (film model, edge radius).
std::string group_name(const Study& s, const Group& g);

}  // namespace bubbledem::study
