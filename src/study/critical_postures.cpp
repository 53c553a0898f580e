#include "bubbledem/study/critical_postures.hpp"

#include <map>
#include <numbers>
#include <optional>
#include <utility>

#include "bubbledem/base/task_pool.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/geometry/postures.hpp"
#include "study/records.hpp"
#include "study/study_tables.hpp"

namespace bubbledem::study {
namespace {

// The quantities averaged over the postures, by their keys in critical.json (empty: tau_c of
// a run that never reached E).
std::vector<std::pair<std::string, std::optional<double>>> averaged(const CaseRecord& r) {
  return {{"critical_offset_um", r.critical_offset_um},
          {"critical_angle_deg", r.critical_angle_deg},
          {"capture_probability", r.capture_probability},
          {"capture_probability_outer", r.capture_probability_outer},
          {"critical_induction_time_ms", r.critical_induction_time_ms},
          {"verrelli_induction_time_ms", r.verrelli_induction_time_ms}};
}

nlohmann::json mean_and_std(const std::vector<CaseRecord>& records, bool want_std) {
  std::map<std::string, std::vector<double>> values;
  for (const auto& r : records)
    for (const auto& [key, x] : averaged(r)) {
      std::vector<double>& v = values[key];
      if (x) v.push_back(*x);
    }
  nlohmann::json out;
  for (const auto& [key, v] : values) {
    Stat s = stat_of(v);
    out[key] = want_std ? s.std : s.mean;
  }
  return out;
}

}  // namespace

std::vector<int> requested_postures(std::optional<int> index, const Shape& shape, const Params& p) {
  if (shape.is_sphere) return {0};
  if (!index) return {p.posture};
  if (*index >= 0 && *index < kPostureCount) return {*index};
  throw InputError("--posture '" + std::to_string(*index) + "': expected an index 0..11 or \"all\"");
}

std::vector<int> requested_postures(const std::string& text, const Shape& shape, const Params& p) {
  if (shape.is_sphere) return {0};
  if (text.empty()) return {p.posture};
  if (text == "all") {
    std::vector<int> all(kPostureCount);
    for (int i = 0; i < kPostureCount; ++i) all[i] = i;
    return all;
  }
  try {
    size_t used = 0;
    int i = std::stoi(text, &used);
    if (used == text.size() && i >= 0 && i < kPostureCount) return {i};
  } catch (const std::exception&) {
  }
  throw InputError("--posture '" + text + "': expected an index 0..11 or \"all\"");
}

std::vector<PostureCritical> find_critical_postures(const Params& base, const Shape& shape,
                                                    const std::vector<int>& postures, int jobs) {
  std::vector<PostureCritical> found(postures.size());
  std::vector<Task> tasks;
  for (size_t i = 0; i < postures.size(); ++i) {
    bool guessed = i > 0 && base.critical_scan_step_m == 0;
    std::optional<int> after = guessed ? std::optional<int>(0) : std::nullopt;
    tasks.push_back({after, false, [&, i, guessed] {
                       Params p = base;
                       p.posture = postures[i];
                       CriticalOptions o{std::nullopt, RerunTo::rest};
                       if (guessed) o.guess_m = found[0].result.offset_m;
                       found[i] = {postures[i], find_critical(p, shape, o)};
                     }});
  }
  run_tasks(tasks, jobs);
  return found;
}

nlohmann::json critical_json(const Params& p, const Shape& shape,
                             const std::vector<PostureCritical>& found) {
  nlohmann::json j, per = nlohmann::json::array();
  std::vector<CaseRecord> records;
  long trajectories = 0;
  for (const auto& f : found) {
    records.push_back(critical_record(f.result));
    nlohmann::json r = to_json(records.back());
    if (!shape.is_sphere) {
      r["posture"] = f.posture;
      r["posture_down_axis"] = geometry::down_axis(geometry::default_postures().at(f.posture));
    }
    trajectories += f.result.trajectories;
    per.push_back(r);
  }
  if (found.size() == 1) {
    j = per[0];
  } else {
    j = mean_and_std(records, false);
    j["std"] = mean_and_std(records, true);
    j["per_posture"] = per;
    j["trajectories"] = trajectories;
    int non_monotonic = 0;
    for (const auto& r : records) non_monotonic += r.monotonic == false;
    j["non_monotonic_postures"] = non_monotonic;
  }
  j["shape"] = shape.name;
  j["sphericity"] = shape.sphericity();
  j["theta_deg"] = p.contact_angle_rad * 180 / std::numbers::pi;
  j["tolerance_um"] = p.critical_tolerance_m * 1e6;
  j["parameters"] = params_to_json(p);
  return j;
}

}  // namespace bubbledem::study
