#include "study/study_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>

#include "bubbledem/geometry/postures.hpp"

namespace bubbledem::study {
namespace {

std::string num(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }
std::string num(const std::optional<double>& v, int decimals) { return v ? num(*v, decimals) : ""; }

// The transitions as one CSV cell, inner to outer: "112.250;330.500".
std::string offsets_cell(const std::vector<TransitionRecord>& transitions) {
  std::string out;
  for (const auto& t : transitions) out += (out.empty() ? "" : ";") + num(t.offset_um, 3);
  return out;
}

std::string bool_cell(const std::optional<bool>& v) { return v ? (*v ? "true" : "false") : ""; }

std::string posture_columns(const std::string& label) {
  if (label.empty()) return ",";
  int i = std::stoi(label);
  return geometry::down_axis(geometry::default_postures().at(i)) + "," +
         num(geometry::default_posture_twist_deg(i), 0);
}

std::string axes_header(const Study& s) {
  std::string h;
  for (const auto& ax : s.axes) {
    h += ax.def.column + ",";
    if (ax.def.column == "shape") h += "sphericity,";
    if (ax.def.column == "posture") h += "posture_down_axis,posture_twist_deg,";
  }
  return h;
}

std::string axes_row(const Study& s, const std::vector<std::string>& labels, int shape) {
  std::string row;
  for (size_t a = 0; a < s.axes.size(); ++a) {
    row += labels[a] + ",";
    if (s.axes[a].def.column == "shape") row += num(s.shapes[shape].sphericity(), 4) + ",";
    if (s.axes[a].def.column == "posture") row += posture_columns(labels[a]) + ",";
  }
  return row;
}

void add(Stat& st, std::vector<double>& v) { st = stat_of(v); }

// study.csv's columns from critical_offset_um on: their names, and a record's cells.
constexpr std::string_view kRecordHeader =
    "critical_offset_um,bracket_low_um,bracket_high_um,critical_angle_deg,"
    "capture_probability_percent,capture_probability_outer_percent,critical_induction_time_ms,"
    "verrelli_induction_time_ms,terminal_velocity_mm_s,speed_at_collision_mm_s,"
    "speed_at_D_mm_s,speed_at_E_mm_s,rotation_D_to_E_deg,stages_seen,"
    "monotonic,transitions_um,trajectories,steps";

std::string record_cells(const CaseRecord& r) {
  if (!r.error.empty())  // a failed case, its cells empty: report.md says why
    return std::string(std::count(kRecordHeader.begin(), kRecordHeader.end(), ','), ',');
  const EventRecord& e = r.events;
  return num(r.critical_offset_um, 3) + "," + num(r.bracket_lo_um, 3) + "," +
         num(r.bracket_hi_um, 3) + "," + num(r.critical_angle_deg, 3) + "," +
         num(r.capture_probability * 100, 3) + "," + num(r.capture_probability_outer * 100, 3) +
         "," + num(r.critical_induction_time_ms, 3) + "," + num(r.verrelli_induction_time_ms, 3) +
         "," + num(e.terminal_velocity_mm_s, 3) + "," + num(e.speed_at_collision_mm_s, 3) + "," +
         num(e.speed_at_D_mm_s, 3) + "," + num(e.speed_at_E_mm_s, 3) + "," +
         num(e.rotation_D_to_E_deg, 2) + "," + std::to_string(e.stages_seen) + "," +
         bool_cell(r.monotonic) + "," + offsets_cell(r.transitions) + "," +
         std::to_string(r.trajectories) + "," + std::to_string(r.steps);
}

}  // namespace

Stat stat_of(const std::vector<double>& v) {
  Stat s;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  for (double x : v) s.mean += x / s.n;
  if (s.n > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

std::vector<Group> group_cases(const Study& s, const std::vector<Case>& cases,
                               const std::vector<CaseRecord>& records) {
  std::vector<Group> groups;
  std::map<std::vector<std::string>, size_t> index;
  std::vector<std::array<std::vector<double>, 7>> values;
  for (const auto& c : cases) {
    if (!records[c.index].error.empty()) continue;  // failed: listed in report.md
    std::vector<std::string> key = c.labels;
    key[s.axis_index("posture")] = "";
    auto [it, fresh] = index.emplace(key, groups.size());
    if (fresh) {
      Group g;
      g.labels = key;
      g.shape = c.shape;
      g.theta_deg = std::stod(c.labels[s.axis_index("theta_deg")]);
      g.min_stages_seen = 5;
      groups.push_back(g);
      values.emplace_back();
    }
    const CaseRecord& r = records[c.index];
    auto& v = values[it->second];
    v[0].push_back(r.critical_angle_deg);
    v[1].push_back(r.capture_probability * 100);
    if (r.critical_induction_time_ms) v[2].push_back(*r.critical_induction_time_ms);
    v[3].push_back(r.verrelli_induction_time_ms);
    v[4].push_back(r.critical_offset_um);
    v[5].push_back(r.events.rotation_D_to_E_deg.value_or(0));
    double outer = r.capture_probability_outer * 100;
    v[6].push_back(outer);
    Group& g = groups[it->second];
    g.min_stages_seen = std::min(g.min_stages_seen, r.events.stages_seen);
    g.monotonic_checked += r.monotonic.has_value();
    g.non_monotonic += r.monotonic == false;
    g.max_capture_gap_percent = std::max(g.max_capture_gap_percent, std::abs(v[1].back() - outer));
  }
  for (size_t i = 0; i < groups.size(); ++i) {
    Group& g = groups[i];
    auto& v = values[i];
    add(g.angle_deg, v[0]), add(g.capture_percent, v[1]), add(g.induction_ms, v[2]);
    add(g.verrelli_ms, v[3]), add(g.offset_um, v[4]), add(g.rotation_deg, v[5]);
    add(g.capture_outer_percent, v[6]);
  }
  return groups;
}

std::string study_csv(const Study& s, const std::vector<Case>& cases,
                      const std::vector<CaseRecord>& records) {
  std::string out = "case," + axes_header(s) + std::string(kRecordHeader) + "\n";
  for (const auto& c : cases)
    out += c.id + "," + axes_row(s, c.labels, c.shape) + record_cells(records[c.index]) + "\n";
  return out;
}

std::string summary_csv(const Study& s, const std::vector<Group>& groups) {
  std::string out;
  for (size_t a = 0; a < s.axes.size(); ++a)
    if (s.axes[a].def.column != "posture") out += s.axes[a].def.column + (a == 0 ? ",sphericity," : ",");
  out += "postures,critical_offset_mean_um,critical_offset_std_um,critical_angle_mean_deg,"
         "critical_angle_std_deg,capture_probability_mean_percent,"
         "capture_probability_std_percent,capture_probability_outer_mean_percent,"
         "capture_probability_outer_std_percent,non_monotonic_postures,"
         "critical_induction_time_mean_ms,"
         "critical_induction_time_std_ms,verrelli_induction_time_mean_ms,"
         "rotation_D_to_E_mean_deg\n";
  for (const auto& g : groups) {
    for (size_t a = 0; a < s.axes.size(); ++a)
      if (s.axes[a].def.column != "posture")
        out += a == 0 ? fmt::format("{},{},", g.labels[a], num(s.shapes[g.shape].sphericity(), 4))
                      : g.labels[a] + ",";
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", g.angle_deg.n,
                       num(g.offset_um.mean, 3), num(g.offset_um.std, 3), num(g.angle_deg.mean, 3),
                       num(g.angle_deg.std, 3), num(g.capture_percent.mean, 3),
                       num(g.capture_percent.std, 3), num(g.capture_outer_percent.mean, 3),
                       num(g.capture_outer_percent.std, 3), g.non_monotonic,
                       num(g.induction_ms.mean, 3), num(g.induction_ms.std, 3),
                       num(g.verrelli_ms.mean, 3), num(g.rotation_deg.mean, 2));
  }
  return out;
}

std::string group_name(const Study& s, const Group& g) {
  std::string n = g.labels[0];
  for (size_t a = 1; a < s.axes.size(); ++a)
    if (s.is_further(a) && !g.labels[a].empty()) n += " / " + g.labels[a];
  return n;
}

}  // namespace bubbledem::study
