#pragma once
// Runs a study end to end: every case (in parallel, journaled, resumable) and the collision
// runs, then writes study.csv, summary.csv, report.md and study.json to the output directory.
#include <string>

#include "bubbledem/study/study.hpp"

namespace bubbledem::study {

struct RunSettings {
  std::string out;
  int jobs = 1;
  bool terminal = false;  // progress display in place (else log lines)
};

struct RunTotals {
  int cases = 0, resumed = 0;  // cases in the study, and those taken from the journal
  long trajectories = 0, steps = 0;
};

RunTotals run_study(const Study& s, const RunSettings& settings);

}  // namespace bubbledem::study
