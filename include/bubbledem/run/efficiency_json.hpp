#pragma once
// efficiency.json (`bubbledem efficiency`, docs/flow.md): the efficiencies, the grazing
// offset, the flow's numbers, the correlations and the resolved parameters.
#include <nlohmann/json.hpp>

#include "bubbledem/params.hpp"
#include "bubbledem/run/efficiency.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

nlohmann::json efficiency_json(const EfficiencyResult& e, const Params& p, const Shape& shape);

}  // namespace bubbledem
