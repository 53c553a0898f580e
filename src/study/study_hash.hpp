#pragma once
// The resolved study as JSON, and its hash: what a journal is checked against on resume.
#include <nlohmann/json.hpp>
#include <string>

#include "bubbledem/study/study.hpp"

namespace bubbledem::study {

// Everything that decides the results: base parameters (every key), axes, collision runs,
// the shapes' geometry and the search algorithm's version.
nlohmann::json resolved_study_json(const Study& s);
// FNV-1a (64 bit) of resolved_study_json's compact dump, as 16 hex digits.
std::string study_hash(const Study& s);

}  // namespace bubbledem::study
