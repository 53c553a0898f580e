#pragma once
// Runs a study end to end: every case (in parallel, journaled, resumable) and the collision
// runs, then writes study.csv, summary.csv, report.md and study.json to the output directory.
#include <functional>
#include <string>

#include "bubbledem/study/study.hpp"

namespace bubbledem::study {

struct RunSettings {
  std::string out;
  int jobs = 1;
  bool terminal = false;  // progress display in place (else log lines)
  // Called instead of the display after each finished case (cases done, of total; the
  // journal's count first when resuming), one call at a time, from the worker threads.
  std::function<void(int done, int total)> on_progress;
};

struct RunTotals {
  int cases = 0, resumed = 0;  // cases in the study, and those taken from the journal
  long trajectories = 0, steps = 0;
};

RunTotals run_study(const Study& s, const RunSettings& settings);

}  // namespace bubbledem::study
