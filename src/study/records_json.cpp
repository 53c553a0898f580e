// The records as the journal stores them, flat JSON objects keyed by the fields' names, and
// back: a field that is missing or of the wrong type is an InputError naming its key.
#include <fmt/format.h>

#include <climits>
#include <tuple>
#include <utility>

#include "bubbledem/error.hpp"
#include "bubbledem/study/records.hpp"

namespace bubbledem::study {
namespace {

using nlohmann::json;

json nullable(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json nullable(const std::optional<bool>& v) { return v ? json(*v) : json(nullptr); }

constexpr std::pair<CriticalOutcome, const char*> kOutcomes[] = {
    {CriticalOutcome::bracketed, "bracketed"},
    {CriticalOutcome::never_captured, "never_captured"},
    {CriticalOutcome::always_captured, "always_captured"}};

const char* outcome_name(CriticalOutcome o) {
  for (const auto& [value, name] : kOutcomes)
    if (value == o) return name;
  return "bracketed";
}

void put_events(json& j, const EventRecord& e) {
  j["terminal_velocity_mm_s"] = e.terminal_velocity_mm_s;
  j["speed_at_collision_mm_s"] = nullable(e.speed_at_collision_mm_s);
  j["speed_at_D_mm_s"] = nullable(e.speed_at_D_mm_s);
  j["speed_at_E_mm_s"] = nullable(e.speed_at_E_mm_s);
  j["t_B_ms"] = nullable(e.t_B_ms);
  j["t_C_ms"] = nullable(e.t_C_ms);
  j["t_D_ms"] = nullable(e.t_D_ms);
  j["t_E_ms"] = nullable(e.t_E_ms);
  j["stages_seen"] = e.stages_seen;
  j["rotation_D_to_E_deg"] = nullable(e.rotation_D_to_E_deg);
}

json transition_json(const TransitionRecord& t) {
  return {{"offset_um", t.offset_um},
          {"bracket_um", json::array({t.bracket_lo_um, t.bracket_hi_um})},
          {"capture", t.capture_ends ? "ends" : "begins"},
          {"collision_angle_deg", t.collision_angle_deg},
          {"induction_time_ms", nullable(t.induction_time_ms)}};
}

[[noreturn]] void fail(const std::string& key, const std::string& message) {
  throw InputError(InputSource{"", 0, key}, message);
}

[[noreturn]] void wrong_type(const std::string& key, const char* expected, const json& v) {
  fail(key, fmt::format("expected {}, got {}", expected, v.type_name()));
}

double as_number(const json& v, const std::string& key) {
  if (!v.is_number()) wrong_type(key, "a number", v);
  return v.get<double>();
}

std::optional<double> as_nullable_number(const json& v, const std::string& key) {
  if (v.is_null()) return std::nullopt;
  if (!v.is_number()) wrong_type(key, "a number or null", v);
  return v.get<double>();
}

// One JSON object's fields, at a path in the record ("" or "transitions[1]").
class Fields {
 public:
  Fields(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) wrong_type(path_, "an object", j_);
  }
  std::string name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const json& at(const std::string& key) const {
    auto it = j_.find(key);
    if (it == j_.end()) fail(name(key), "missing");
    return *it;
  }
  double number(const std::string& key) const { return as_number(at(key), name(key)); }
  std::optional<double> nullable_number(const std::string& key) const {
    return as_nullable_number(at(key), name(key));
  }
  long integer(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_integer()) wrong_type(name(key), "an integer", v);
    return v.get<long>();
  }
  int small_integer(const std::string& key) const {
    long v = integer(key);
    if (v < INT_MIN || v > INT_MAX) fail(name(key), fmt::format("{} is out of range", v));
    return static_cast<int>(v);
  }
  bool boolean(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_boolean()) wrong_type(name(key), "true or false", v);
    return v.get<bool>();
  }
  std::optional<bool> nullable_boolean(const std::string& key) const {
    const json& v = at(key);
    if (v.is_null()) return std::nullopt;
    if (!v.is_boolean()) wrong_type(name(key), "true, false or null", v);
    return v.get<bool>();
  }
  std::string text(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) wrong_type(name(key), "a string", v);
    return v.get<std::string>();
  }
  // One of `names` (index into it).
  size_t choice(const std::string& key, const std::vector<std::string>& names) const {
    std::string v = text(key), all;
    for (size_t i = 0; i < names.size(); ++i) {
      if (v == names[i]) return i;
      all += (i ? ", " : "") + names[i];
    }
    fail(name(key), fmt::format("'{}' is not one of {}", v, all));
  }
  // An array (of `size` elements, unless npos).
  const json& array(const std::string& key, size_t size = std::string::npos) const {
    const json& v = at(key);
    if (!v.is_array()) wrong_type(name(key), "an array", v);
    if (size != std::string::npos && v.size() != size)
      fail(name(key), fmt::format("expected {} values, got {}", size, v.size()));
    return v;
  }
  std::pair<double, double> number_pair(const std::string& key) const {
    const json& v = array(key, 2);
    return {as_number(v[0], name(key) + "[0]"), as_number(v[1], name(key) + "[1]")};
  }

 private:
  const json& j_;
  std::string path_;
};

EventRecord events_from(const Fields& f) {
  EventRecord e;
  e.terminal_velocity_mm_s = f.number("terminal_velocity_mm_s");
  e.speed_at_collision_mm_s = f.nullable_number("speed_at_collision_mm_s");
  e.speed_at_D_mm_s = f.nullable_number("speed_at_D_mm_s");
  e.speed_at_E_mm_s = f.nullable_number("speed_at_E_mm_s");
  e.t_B_ms = f.nullable_number("t_B_ms");
  e.t_C_ms = f.nullable_number("t_C_ms");
  e.t_D_ms = f.nullable_number("t_D_ms");
  e.t_E_ms = f.nullable_number("t_E_ms");
  e.stages_seen = f.small_integer("stages_seen");
  e.rotation_D_to_E_deg = f.nullable_number("rotation_D_to_E_deg");
  return e;
}

TransitionRecord transition_from(const Fields& t) {
  TransitionRecord x;
  x.offset_um = t.number("offset_um");
  std::tie(x.bracket_lo_um, x.bracket_hi_um) = t.number_pair("bracket_um");
  x.capture_ends = t.choice("capture", {"ends", "begins"}) == 0;
  x.collision_angle_deg = t.number("collision_angle_deg");
  x.induction_time_ms = t.nullable_number("induction_time_ms");
  return x;
}

// transitions, and transitions_um, which must hold their offsets.
std::vector<TransitionRecord> transitions_from(const Fields& f) {
  const json& all = f.array("transitions");
  std::vector<TransitionRecord> out;
  for (size_t i = 0; i < all.size(); ++i)
    out.push_back(transition_from(Fields(all[i], fmt::format("transitions[{}]", i))));
  const json& offsets = f.array("transitions_um", out.size());
  for (size_t i = 0; i < out.size(); ++i)
    if (as_number(offsets[i], fmt::format("transitions_um[{}]", i)) != out[i].offset_um)
      fail(fmt::format("transitions_um[{}]", i), "differs from transitions[].offset_um");
  return out;
}

}  // namespace

json failed_record(const std::string& message) { return {{"error", message}}; }

std::string failure_of(const json& record) {
  auto it = record.is_object() ? record.find("error") : record.end();
  return it != record.end() && it->is_string() ? it->get<std::string>() : std::string();
}

json to_json(const CaseRecord& r) {
  if (!r.error.empty()) return failed_record(r.error);
  json j;
  put_events(j, r.events);
  j["critical_offset_um"] = r.critical_offset_um;
  j["bracket_um"] = json::array({r.bracket_lo_um, r.bracket_hi_um});
  j["outcome"] = outcome_name(r.outcome);
  j["critical_angle_deg"] = r.critical_angle_deg;
  j["capture_probability"] = r.capture_probability;
  j["capture_probability_outer"] = r.capture_probability_outer;
  j["critical_induction_time_ms"] = nullable(r.critical_induction_time_ms);
  j["verrelli_induction_time_ms"] = r.verrelli_induction_time_ms;
  json offsets = json::array(), all = json::array();
  for (const auto& t : r.transitions) {
    offsets.push_back(t.offset_um);
    all.push_back(transition_json(t));
  }
  j["transitions_um"] = offsets;
  j["transitions"] = all;
  j["monotonic"] = nullable(r.monotonic);
  j["scan_step_um"] = r.scan_step_um;
  j["trajectories"] = r.trajectories;
  j["steps"] = r.steps;
  return j;
}

json to_json(const CollisionRecord& r) {
  if (!r.error.empty()) return failed_record(r.error);
  json j;
  put_events(j, r.events);
  j["x0_um"] = r.x0_um;
  j["collision_angle_deg"] = nullable(r.collision_angle_deg);
  j["captured"] = r.captured;
  j["end_reason"] = end_reason_name(r.end_reason);
  j["induction_time_ms"] = nullable(r.induction_time_ms);
  j["max_speed_after_C_mm_s"] = r.max_speed_after_C_mm_s;
  j["max_speed_polar_angle_deg"] = r.max_speed_polar_angle_deg;
  j["speed_extrema_D_to_E_mm_s"] = r.speed_extrema_D_to_E_mm_s;
  json durations = json::array();
  for (const auto& d : r.stage_durations_ms) durations.push_back(nullable(d));
  j["stage_durations_ms"] = durations;
  j["trajectories"] = r.trajectories;
  j["steps"] = r.steps;
  return j;
}

CaseRecord case_record_from_json(const json& j) {
  Fields f(j, "");
  CaseRecord r;
  if ((r.error = failure_of(j)) != "") return r;
  r.events = events_from(f);
  std::vector<std::string> outcomes;
  for (const auto& o : kOutcomes) outcomes.push_back(o.second);
  r.outcome = kOutcomes[f.choice("outcome", outcomes)].first;
  r.critical_offset_um = f.number("critical_offset_um");
  std::tie(r.bracket_lo_um, r.bracket_hi_um) = f.number_pair("bracket_um");
  r.critical_angle_deg = f.number("critical_angle_deg");
  r.capture_probability = f.number("capture_probability");
  r.capture_probability_outer = f.number("capture_probability_outer");
  r.critical_induction_time_ms = f.nullable_number("critical_induction_time_ms");
  r.verrelli_induction_time_ms = f.number("verrelli_induction_time_ms");
  r.transitions = transitions_from(f);
  r.monotonic = f.nullable_boolean("monotonic");
  r.scan_step_um = f.number("scan_step_um");
  r.trajectories = f.small_integer("trajectories");
  r.steps = f.integer("steps");
  return r;
}

CollisionRecord collision_record_from_json(const json& j) {
  Fields f(j, "");
  CollisionRecord r;
  if ((r.error = failure_of(j)) != "") return r;
  r.events = events_from(f);
  r.x0_um = f.number("x0_um");
  r.collision_angle_deg = f.nullable_number("collision_angle_deg");
  r.captured = f.boolean("captured");
  std::vector<std::string> reasons;
  for (const auto& e : kEndReasons) reasons.push_back(e.name);
  r.end_reason = kEndReasons[f.choice("end_reason", reasons)].reason;
  r.induction_time_ms = f.nullable_number("induction_time_ms");
  r.max_speed_after_C_mm_s = f.number("max_speed_after_C_mm_s");
  r.max_speed_polar_angle_deg = f.number("max_speed_polar_angle_deg");
  const json& extrema = f.array("speed_extrema_D_to_E_mm_s");
  for (size_t i = 0; i < extrema.size(); ++i)
    r.speed_extrema_D_to_E_mm_s.push_back(
        as_number(extrema[i], fmt::format("speed_extrema_D_to_E_mm_s[{}]", i)));
  const json& durations = f.array("stage_durations_ms", r.stage_durations_ms.size());
  for (size_t i = 0; i < r.stage_durations_ms.size(); ++i)
    r.stage_durations_ms[i] =
        as_nullable_number(durations[i], fmt::format("stage_durations_ms[{}]", i));
  r.trajectories = f.small_integer("trajectories");
  r.steps = f.integer("steps");
  return r;
}

json round_trip(const json& record) { return json::parse(record.dump()); }

}  // namespace bubbledem::study
