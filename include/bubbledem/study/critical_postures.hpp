#pragma once
// One case of `critical`: the critical search for one posture or several (in parallel), and
// critical.json, what `bubbledem critical` writes and bubbledem.critical() returns.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/run/critical.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem::study {

struct PostureCritical {
  int posture = 0;
  CriticalResult result;
};

// The postures a request names: "" the parameters' release.posture, "all" the 12, or an index
// 0..11; the sphere has one (0). Throws InputError naming "--posture".
std::vector<int> requested_postures(const std::string& text, const Shape& shape, const Params& p);
// The same for an index (empty: release.posture), refused with the same message.
std::vector<int> requested_postures(std::optional<int> index, const Shape& shape, const Params& p);

// The critical search of each posture on `jobs` threads (rerun to rest: at_critical is what
// `simulate` writes). Without a scan (critical.scan_step_um = 0) posture k > first starts from
// the first posture's R_c (the study's rule), so the answers do not depend on `jobs`.
std::vector<PostureCritical> find_critical_postures(const Params& base, const Shape& shape,
                                                    const std::vector<int>& postures, int jobs);

// critical.json: one posture's record, or with several the means, `std` and `per_posture`;
// with the shape, sphericity, theta, tolerance and the resolved parameters.
nlohmann::json critical_json(const Params& p, const Shape& shape,
                             const std::vector<PostureCritical>& found);

}  // namespace bubbledem::study
