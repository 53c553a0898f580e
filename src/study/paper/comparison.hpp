#pragma once
// report.md's tables beside the paper (docs/model.md section 10): the terminal velocity, the
// critical collision angle phi_c, the capture probability P_cap and the critical induction
// time tau_c, each with the paper's value, ours and the difference.
#include <string>
#include <vector>

#include "study/records.hpp"
#include "study/paper/paper_table.hpp"

namespace bubbledem::study::paper {

// The four sections, in that order; `records`: the case records.
std::string comparison_sections(const Lookup& L, const std::vector<CaseRecord>& records);

}  // namespace bubbledem::study::paper
