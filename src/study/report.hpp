#pragma once
// report.md: our study beside the paper's numbers (docs/model.md section 10), each difference,
// each qualitative finding tested, and the Figure 7 runs stage by stage.
#include <string>
#include <vector>

#include "study/records.hpp"
#include "bubbledem/study/study.hpp"
#include "study/study_tables.hpp"

namespace bubbledem::study {

std::string study_report(const Study& s, const std::vector<Case>& cases,
                         const std::vector<CaseRecord>& case_records,
                         const std::vector<Group>& groups,
                         const std::vector<CollisionRecord>& collision_records);

}  // namespace bubbledem::study
