#pragma once
// report.md's "Capture along the release line": per shape, contact angle and further-axis
// value (film model, edge radius), how many postures are not captured exactly on [0, R_c]
// and how far the captured area fraction and the paper's (R_c/R_b)^2 differ.
#include <string>
#include <vector>

#include "bubbledem/study/study.hpp"
#include "study/study_tables.hpp"

namespace bubbledem::study {

std::string release_line_section(const Study& s, const std::vector<Group>& groups);

}  // namespace bubbledem::study
