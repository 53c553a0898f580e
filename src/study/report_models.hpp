#pragma once
// report.md's side-by-side sections for the further axes: with a film_models axis (issue 6)
// or an edge_radii_um axis, phi_c, P_cap and tau_c per shape and angle at each of its values
// beside the paper's, and how much of the paper's shape effect (irregular minus sphere) each
// value reproduces (other further axes at their first value). Empty without such an axis.
#include <string>
#include <vector>

#include "study/records.hpp"
#include "bubbledem/study/study.hpp"
#include "study/study_tables.hpp"

namespace bubbledem::study {

std::string further_axis_sections(const Study& s, const std::vector<Case>& cases,
                                  const std::vector<CaseRecord>& records,
                                  const std::vector<Group>& groups);

}  // namespace bubbledem::study
