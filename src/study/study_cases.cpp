// The cases of a study: the product of its axes (study.hpp), with a fixed neighbour rule.
#include <fmt/format.h>

#include <map>

#include "bubbledem/config.hpp"
#include "bubbledem/study/study.hpp"

namespace bubbledem::study {
namespace {

std::string case_id(const Study& s, const std::vector<std::string>& labels) {
  std::string id = labels[0];
  for (size_t a = 1; a < labels.size(); ++a)
    if (!labels[a].empty()) id += "/" + s.axes[a].def.column + "=" + labels[a];
  return id;
}

void expand(const Study& s, size_t axis, std::vector<std::string>& labels, Params p, int shape,
            std::vector<Case>& out) {
  if (axis == s.axes.size()) {
    Case c;
    c.index = static_cast<int>(out.size());
    c.labels = labels;
    c.id = case_id(s, labels);
    c.shape = shape;
    c.params = p;
    out.push_back(std::move(c));
    return;
  }
  const Axis& ax = s.axes[axis];
  if (ax.def.ignored_for_sphere && s.shapes[shape].is_sphere) {
    labels[axis] = "";
    expand(s, axis + 1, labels, p, shape, out);
    return;
  }
  for (size_t i = 0; i < ax.values.size(); ++i) {
    Params q = p;
    set_key(q, ax.def.config_key, ax.values[i], {s.file, 0, ""});
    labels[axis] = ax.labels[i];
    expand(s, axis + 1, labels, q, axis == 0 ? static_cast<int>(i) : shape, out);
  }
}

// Neighbour rule: the first posture's case, or for the first posture the sphere's case.
std::optional<int> neighbour(const Study& s, const Case& c, const std::map<std::string, int>& ids) {
  std::vector<std::string> l = c.labels;
  const size_t posture = s.axis_index("posture");
  if (!l[posture].empty() && l[posture] != s.axes[posture].labels.front()) {
    l[posture] = s.axes[posture].labels.front();
  } else if (!s.shapes[c.shape].is_sphere) {
    l[0] = "sphere";
    l[posture] = "";
  } else {
    return std::nullopt;
  }
  auto it = ids.find(case_id(s, l));
  return it == ids.end() ? std::nullopt : std::optional<int>(it->second);
}

}  // namespace

std::vector<Case> enumerate_cases(const Study& s) {
  std::vector<Case> out;
  std::vector<std::string> labels(s.axes.size());
  expand(s, 0, labels, s.base, 0, out);
  std::map<std::string, int> ids;
  for (const auto& c : out) ids[c.id] = c.index;
  // With a scan (critical.scan_step_um > 0) a guess would not save a run: cases are independent.
  for (auto& c : out)
    if (c.params.critical_scan_step_m == 0) c.guess_from = neighbour(s, c, ids);
  return out;
}

Params collision_run_params(const Study& s, const CollisionRun& run) {
  Params p = s.base;
  set_key(p, "shape.name", run.shape, {s.file, 0, ""});
  set_key(p, "chemistry.contact_angle_deg", run.theta_deg, {s.file, 0, ""});
  return p;
}

}  // namespace bubbledem::study
