#include "study/study_tables.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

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

// One cell per column, comma-separated.
template <class Column, size_t N, class Cell>
std::string joined(const Column (&columns)[N], Cell cell) {
  std::string out;
  for (const Column& c : columns) out += (&c == columns ? "" : ",") + std::string(cell(c));
  return out;
}

template <class Column, size_t N>
std::string header(const Column (&columns)[N]) {
  return joined(columns, [](const Column& c) { return c.name; });
}

using R = const CaseRecord&;
using G = const Group&;

// study.csv's columns from critical_offset_um on: each one's name and a record's cell.
struct RecordColumn {
  const char* name;
  std::string (*cell)(R r);
};

constexpr RecordColumn kRecordColumns[] = {
    {"critical_offset_um", [](R r) { return num(r.critical_offset_um, 3); }},
    {"bracket_low_um", [](R r) { return num(r.bracket_lo_um, 3); }},
    {"bracket_high_um", [](R r) { return num(r.bracket_hi_um, 3); }},
    {"critical_angle_deg", [](R r) { return num(r.critical_angle_deg, 3); }},
    {"capture_probability_percent", [](R r) { return num(r.capture_probability * 100, 3); }},
    {"capture_probability_outer_percent",
     [](R r) { return num(r.capture_probability_outer * 100, 3); }},
    {"critical_induction_time_ms", [](R r) { return num(r.critical_induction_time_ms, 3); }},
    {"verrelli_induction_time_ms", [](R r) { return num(r.verrelli_induction_time_ms, 3); }},
    {"terminal_velocity_mm_s", [](R r) { return num(r.events.terminal_velocity_mm_s, 3); }},
    {"speed_at_collision_mm_s", [](R r) { return num(r.events.speed_at_collision_mm_s, 3); }},
    {"speed_at_D_mm_s", [](R r) { return num(r.events.speed_at_D_mm_s, 3); }},
    {"speed_at_E_mm_s", [](R r) { return num(r.events.speed_at_E_mm_s, 3); }},
    {"rotation_D_to_E_deg", [](R r) { return num(r.events.rotation_D_to_E_deg, 2); }},
    {"stages_seen", [](R r) { return std::to_string(r.events.stages_seen); }},
    {"monotonic", [](R r) { return bool_cell(r.monotonic); }},
    {"transitions_um", [](R r) { return offsets_cell(r.transitions); }},
    {"trajectories", [](R r) { return std::to_string(r.trajectories); }},
    {"steps", [](R r) { return std::to_string(r.steps); }}};


std::string record_cells(R r) {  // a failed case's cells are empty: report.md says why
  return joined(kRecordColumns,
                [&](const RecordColumn& c) { return r.error.empty() ? c.cell(r) : ""; });
}

// What a group keeps over its postures: each statistic and a record's value for it (empty:
// the record has none, as a case without an induction time).
struct GroupStat {
  Stat Group::*stat;
  std::optional<double> (*value)(R r);
};

constexpr GroupStat kGroupStats[] = {
    {&Group::angle_deg, [](R r) -> std::optional<double> { return r.critical_angle_deg; }},
    {&Group::capture_percent,
     [](R r) -> std::optional<double> { return r.capture_probability * 100; }},
    {&Group::induction_ms, [](R r) { return r.critical_induction_time_ms; }},
    {&Group::verrelli_ms,
     [](R r) -> std::optional<double> { return r.verrelli_induction_time_ms; }},
    {&Group::offset_um, [](R r) -> std::optional<double> { return r.critical_offset_um; }},
    {&Group::rotation_deg,
     [](R r) -> std::optional<double> { return r.events.rotation_D_to_E_deg.value_or(0); }},
    {&Group::capture_outer_percent,
     [](R r) -> std::optional<double> { return r.capture_probability_outer * 100; }}};

// summary.csv's columns from postures on: each one's name and a group's cell.
struct GroupColumn {
  const char* name;
  std::string (*cell)(G g);
};

constexpr GroupColumn kSummaryColumns[] = {
    {"postures", [](G g) { return std::to_string(g.angle_deg.n); }},
    {"critical_offset_mean_um", [](G g) { return num(g.offset_um.mean, 3); }},
    {"critical_offset_std_um", [](G g) { return num(g.offset_um.std, 3); }},
    {"critical_angle_mean_deg", [](G g) { return num(g.angle_deg.mean, 3); }},
    {"critical_angle_std_deg", [](G g) { return num(g.angle_deg.std, 3); }},
    {"capture_probability_mean_percent", [](G g) { return num(g.capture_percent.mean, 3); }},
    {"capture_probability_std_percent", [](G g) { return num(g.capture_percent.std, 3); }},
    {"capture_probability_outer_mean_percent",
     [](G g) { return num(g.capture_outer_percent.mean, 3); }},
    {"capture_probability_outer_std_percent",
     [](G g) { return num(g.capture_outer_percent.std, 3); }},
    {"non_monotonic_postures", [](G g) { return std::to_string(g.non_monotonic); }},
    {"critical_induction_time_mean_ms", [](G g) { return num(g.induction_ms.mean, 3); }},
    {"critical_induction_time_std_ms", [](G g) { return num(g.induction_ms.std, 3); }},
    {"verrelli_induction_time_mean_ms", [](G g) { return num(g.verrelli_ms.mean, 3); }},
    {"rotation_D_to_E_mean_deg", [](G g) { return num(g.rotation_deg.mean, 2); }}};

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
  std::vector<std::array<std::vector<double>, std::size(kGroupStats)>> values;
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
    for (size_t k = 0; k < std::size(kGroupStats); ++k)
      if (auto v = kGroupStats[k].value(r)) values[it->second][k].push_back(*v);
    Group& g = groups[it->second];
    g.min_stages_seen = std::min(g.min_stages_seen, r.events.stages_seen);
    g.monotonic_checked += r.monotonic.has_value();
    g.non_monotonic += r.monotonic == false;
    g.max_capture_gap_percent =
        std::max(g.max_capture_gap_percent,
                 std::abs(r.capture_probability * 100 - r.capture_probability_outer * 100));
  }
  for (size_t i = 0; i < groups.size(); ++i)
    for (size_t k = 0; k < std::size(kGroupStats); ++k)
      groups[i].*kGroupStats[k].stat = stat_of(values[i][k]);
  return groups;
}

std::string study_csv(const Study& s, const std::vector<Case>& cases,
                      const std::vector<CaseRecord>& records) {
  std::string out = "case," + axes_header(s) + header(kRecordColumns) + "\n";
  for (const auto& c : cases)
    out += c.id + "," + axes_row(s, c.labels, c.shape) + record_cells(records[c.index]) + "\n";
  return out;
}

std::string summary_csv(const Study& s, const std::vector<Group>& groups) {
  std::string out;
  for (size_t a = 0; a < s.axes.size(); ++a)
    if (s.axes[a].def.column != "posture") out += s.axes[a].def.column + (a == 0 ? ",sphericity," : ",");
  out += header(kSummaryColumns) + "\n";
  for (const auto& g : groups) {
    for (size_t a = 0; a < s.axes.size(); ++a)
      if (s.axes[a].def.column != "posture")
        out += a == 0 ? fmt::format("{},{},", g.labels[a], num(s.shapes[g.shape].sphericity(), 4))
                      : g.labels[a] + ",";
    out += joined(kSummaryColumns, [&](const GroupColumn& c) { return c.cell(g); }) + "\n";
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
