#pragma once
// report.md's "Figure 7": the study's runs at the paper's collision angles (sphere and
// irregular-e at θ = 55.4°, [[study.collision_runs]]) beside the paper's speeds and times,
// stage by stage, and, where our run is not captured, our nearest captured trajectory.
#include <string>
#include <vector>

#include "study/records.hpp"
#include "bubbledem/study/study.hpp"

namespace bubbledem::study::paper {

// `records` per case, `runs` per collision run (Study::collision_runs).
std::string figure7_section(const Study& s, const std::vector<Case>& cases,
                            const std::vector<CaseRecord>& records,
                            const std::vector<CollisionRecord>& runs);

}  // namespace bubbledem::study::paper
