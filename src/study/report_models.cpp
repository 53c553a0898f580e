#include "study/report_models.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "study/paper/paper_reference.hpp"
#include "study/report_lookup.hpp"

namespace bubbledem::study {
namespace {

std::string per_shape_table(const Models& M) {
  const auto& models = M.s.axes[M.axis].labels;
  std::string head = "| shape | θ (°) |", rule = "| --- | ---: |";
  for (const auto& q : kQuantities) {
    for (const auto& m : models) head += fmt::format(" {} {} ({}) |", q.name, M.name(m), q.unit);
    head += fmt::format(" {} paper ({}) |", q.name, q.unit);
    for (size_t k = 0; k <= models.size(); ++k) rule += " ---: |";
  }
  std::string t = head + "\n" + rule + "\n";
  for (const auto& shape : M.s.axes[0].labels)
    for (const auto& theta : M.s.axes[M.s.axis_index("theta_deg")].labels) {
      double th = std::stod(theta);
      if (!M.find(models.front(), shape, th)) continue;
      t += fmt::format("| {} | {} |", shape, theta);
      for (int q = 0; q < 3; ++q) {
        for (const auto& m : models) t += " " + cell(M.get(q, m, shape, th), kQuantities[q].decimals) + " |";
        t += " " + cell(paper_value(q, shape, th), kQuantities[q].decimals) + " |";
      }
      t += "\n";
    }
  return t + "\n";
}

// 100 x as a percent for "{:.0f}", without a "-0" for a share that rounds to nothing.
double percent(double fraction) { return std::fabs(100 * fraction) <= 0.5 ? 0.0 : 100 * fraction; }

// The share of the paper's shape effect a model gives, averaged over the angles it has.
std::string effect_rows(const Models& M, std::string& verdict) {
  const auto& models = M.s.axes[M.axis].labels;
  std::string t = "| quantity | θ (°) | paper |";
  for (const auto& m : models) t += fmt::format(" {} |", M.name(m));
  t += "\n| --- | ---: | ---: |";
  for (size_t k = 0; k < models.size(); ++k) t += " ---: |";
  t += "\n";
  for (int q = 0; q < 3; ++q) {
    std::vector<double> paper_sum(models.size(), 0), model_sum(models.size(), 0);
    std::vector<int> n(models.size(), 0);
    for (int i = 0; i < 3; ++i) {
      double th = paper::kTheta_deg[i], pe = paper_effect(q, i);
      std::string row;
      bool any = false;
      for (size_t k = 0; k < models.size(); ++k) {
        Opt e = M.effect(q, models[k], th);
        row += " " + (e ? fmt::format("{:+.{}f}", *e, kQuantities[q].decimals) : std::string("–")) + " |";
        if (e) any = true, paper_sum[k] += pe, model_sum[k] += *e, ++n[k];
      }
      if (any)
        t += fmt::format("| {} {} ({}) | {} | {:+.{}f} |{}\n", q == 2 ? "sphere − mean(a–f)" : "mean(a–f) − sphere",
                         kQuantities[q].name, kQuantities[q].unit, th, pe, kQuantities[q].decimals, row);
    }
    for (size_t k = 0; k < models.size(); ++k)
      if (n[k] > 0)
        verdict += fmt::format("- {}, {}: {:.0f} % of the paper's shape effect "
                               "(mean over {} angle{}: {:+.{}f} {} against the paper's {:+.{}f} {}).\n",
                               kQuantities[q].name, M.name(models[k]), percent(model_sum[k] / paper_sum[k]), n[k],
                               n[k] > 1 ? "s" : "", model_sum[k] / n[k], kQuantities[q].decimals,
                               kQuantities[q].unit, paper_sum[k] / n[k], kQuantities[q].decimals,
                               kQuantities[q].unit);
  }
  return t + "\n";
}

// The cases of one outcome, by shape and posture, each with its contact angles:
// "irregular-a posture 7 (θ = 35.6, 55.4, 85.7°)".
std::string outcome_list(const Study& s, const std::vector<const Case*>& of) {
  size_t posture = s.axis_index("posture");
  std::vector<std::pair<std::string, std::string>> groups;  // (shape and posture, angles)
  for (const Case* c : of) {
    std::string key = c->labels[0];
    if (posture < c->labels.size() && !c->labels[posture].empty()) key += " posture " + c->labels[posture];
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& e) { return e.first == key; });
    if (g == groups.end()) groups.emplace_back(key, c->labels[1]);
    else g->second += ", " + c->labels[1];
  }
  std::string out;
  for (const auto& [key, angles] : groups)
    out += fmt::format("{}{} (θ = {}°)", out.empty() ? "" : "; ", key, angles);
  return out;
}

// Cases whose whole offset range had one outcome (critical.hpp), per axis value.
std::string uniform_outcomes(const Models& M, const std::vector<Case>& cases,
                             const std::vector<CaseRecord>& records) {
  const Study& s = M.s;
  std::string out;
  for (const auto& m : s.axes[M.axis].labels) {
    int n = 0;
    std::vector<const Case*> never, always;
    for (size_t i = 0; i < cases.size() && i < records.size(); ++i) {
      if (cases[i].labels[M.axis] != m || !M.at(cases[i].labels, m)) continue;
      if (!records[i].error.empty()) continue;  // failed: in its own section
      ++n;
      if (records[i].outcome == CriticalOutcome::never_captured) never.push_back(&cases[i]);
      if (records[i].outcome == CriticalOutcome::always_captured) always.push_back(&cases[i]);
    }
    if (!never.empty())
      out += fmt::format("- {}: {} of {} cases never captured at any offset (R_c = 0, "
                         "P_cap = 0, φ_c the head-on run's collision angle, ≈ 0°; they enter "
                         "the means as such): {}.\n",
                         M.name(m), never.size(), n, outcome_list(s, never));
    if (!always.empty())
      out += fmt::format("- {}: {} of {} cases captured at every offset up to the "
                         "search's limit: {}.\n",
                         M.name(m), always.size(), n, outcome_list(s, always));
  }
  return out.empty() ? "" : out + "\n";
}


// How the sphere's numbers under `value` differ from those under `first`: "φ_c 46.54° against
// 40.27°, ... at θ = 55.4°" at the first angle where any differs (55.4 deg first when the study
// has it), "" where none does, nullopt where the sphere has one case for both (the axis does
// not apply to it).
std::optional<std::string> sphere_difference(const Models& M, const std::string& value,
                                             const std::string& first, const std::vector<double>& thetas) {
  if (M.find(value, "sphere", thetas.front()) == M.find(first, "sphere", thetas.front())) return std::nullopt;
  for (double th : thetas) {
    std::string diff;
    for (int q = 0; q < 3; ++q) {
      std::string a = cell(M.get(q, value, "sphere", th), kQuantities[q].decimals);
      std::string b = cell(M.get(q, first, "sphere", th), kQuantities[q].decimals);
      const std::string unit = std::string(kQuantities[q].unit == std::string("°") ? "" : " ") + kQuantities[q].unit;
      if (a != b)
        diff += fmt::format("{}{} {}{} against {}{}", diff.empty() ? "" : ", ", kQuantities[q].name, a, unit, b, unit);
    }
    if (!diff.empty()) return diff + fmt::format(" at θ = {}°", th);
  }
  return "";
}

// The sphere under each further value of the axis against the first, from the groups the
// tables below show, so that the section's words follow from its numbers.
std::string sphere_sentence(const Models& M) {
  const auto& values = M.s.axes[M.axis].labels;
  std::vector<double> thetas;
  for (const auto& t : M.s.axes[M.s.axis_index("theta_deg")].labels) thetas.push_back(std::stod(t));
  std::stable_partition(thetas.begin(), thetas.end(), [](double t) { return std::abs(t - 55.4) < 1e-6; });
  std::string out;
  for (size_t k = 1; k < values.size(); ++k) {
    std::optional<std::string> diff = sphere_difference(M, values[k], values[0], thetas);
    if (!diff) continue;
    out += diff->empty() ? fmt::format(" The sphere under the {} has the same φ_c, P_cap and τ_c as under the {} "
                                       "at every angle.", M.name(values[k]), M.name(values[0]))
                         : fmt::format(" The sphere under the {} differs from the {}: {}.", M.name(values[k]),
                                       M.name(values[0]), *diff);
  }
  return out;
}

// One section per further axis that a study may compare side by side.
struct AxisSection {
  const char* column;
  const char* title;
  const char* intro;
  const char* each;  // "each model", "each edge radius"
  std::string (*name)(const std::string&);
};
const AxisSection kSections[] = {
    {"film_model", "Film models side by side (`film_models` axis)",
     "Means over the postures, per shape and contact angle, under each film model; the paper's "
     "value where docs/model.md section 10 gives one (all at θ = 55.4°). Under \"clump\" the "
     "sphere is one pebble with the paper's laws; under \"surface\" its lubrication is "
     "Reynolds' squeeze film over the real gap instead of Taylor's.",
     "each model", [](const std::string& m) { return m + " model"; }},
    {"edge_radius_um", "By edge radius (`edge_radii_um` axis)",
     "Means over the postures, per shape and contact angle, at each edge and vertex rounding "
     "radius r_e (`shape.edge_radius_um`, which acts only under film.model = \"surface\"); the "
     "paper's value where docs/model.md section 10 gives one (all at θ = 55.4°). The sphere has no "
     "edges: one case per angle.",
     "each edge radius", [](const std::string& m) { return "r_e = " + m + " µm"; }},
    {"tpcl_model", "Contact-line models side by side (`tpcl_models` axis)",
     "Means over the postures, per shape and contact angle, under each contact-line model "
     "after rupture (docs/model.md section 12); the paper's value where docs/model.md section 10 "
     "gives one (all at θ = 55.4°). Capture is settled at rupture, so only τ_c can differ.",
     "each contact-line model", [](const std::string& m) { return "tpcl " + m; }},
    {"kappa0_1_s", "By contact-line jump frequency (`kappa0_values_1_s` axis)",
     "Means over the postures, per shape and contact angle, at each jump frequency κ⁰ "
     "(`tpcl.kappa0_1_s`, which acts only under tpcl.model = \"kinetic\"); the paper's value "
     "where docs/model.md section 10 gives one (all at θ = 55.4°). Capture is settled at "
     "rupture, so only τ_c can differ.",
     "each κ⁰", [](const std::string& m) { return "κ⁰ = " + m + " s⁻¹"; }},
    {"clump_ratio", "By bubble-pack ratio (`clump_ratios` axis)",
     "Means over the postures, per shape and contact angle, at each bubble-pack ratio "
     "(`clump.ratio`: the smallest pebble radius kept over the largest; film.model = \"clump\", "
     "docs/clump.md); the paper's value where docs/model.md section 10 gives one. The sphere is "
     "one pebble at every ratio.",
     "each ratio", [](const std::string& m) { return "ratio " + m; }},
    {"clump_distance_deg", "By bubble-pack distance (`clump_distances_deg` axis)",
     "Means over the postures, per shape and contact angle, at each bubble-pack distance "
     "(`clump.distance_deg`, the smoothness angle: larger, more pebbles; film.model = "
     "\"clump\", docs/clump.md); the paper's value where docs/model.md section 10 gives one. "
     "The sphere is one pebble at every distance.",
     "each distance", [](const std::string& m) { return "distance " + m + "°"; }},
    {"clump_capillary", "Clump capillary force once or per pebble (`clump_capillaries` axis)",
     "Means over the postures, per shape and contact angle, with the capillary and pressure "
     "forces on every attached pebble (\"pebble\", PFC's per-contact way) or once at the "
     "deepest pebble (\"particle\"; docs/clump.md). Capture is settled at rupture, so only "
     "τ_c can differ.",
     "each way", [](const std::string& m) { return "capillary per " + m; }},
    {"clump_drag", "Clump drag per particle or per pebble (`clump_drags` axis)",
     "Means over the postures, per shape and contact angle, with Stokes drag on the "
     "volume-equivalent sphere (\"particle\") or on every pebble (\"pebble\"; docs/clump.md).",
     "each drag", [](const std::string& m) { return "drag per " + m; }},
};

std::string axis_section(const AxisSection& d, const Study& s, const std::vector<Case>& cases,
                         const std::vector<CaseRecord>& records, const std::vector<Group>& groups) {
  size_t axis = s.axis_index(d.column);
  if (axis >= s.axes.size() || s.axes[axis].labels.size() < 2) return "";
  Models M{s, groups, axis, d.name};
  std::string verdict;
  std::string effects = effect_rows(M, verdict);
  return fmt::format("## {}\n\n{}{}\n\n", d.title, d.intro, sphere_sentence(M)) + per_shape_table(M) +
         uniform_outcomes(M, cases, records) +
         fmt::format("### How much of the paper's shape effect {} reproduces\n\n", d.each) +
         "The paper's shape effect is the mean of irregular-a…f minus the sphere (for τ_c the "
         "sphere minus the mean: the paper finds irregular particles faster).\n\n" +
         (verdict.empty() ? "Not all seven shapes are in this study.\n\n" : effects + verdict + "\n") +
         clump_verdict(M);
}

}  // namespace

std::string further_axis_sections(const Study& s, const std::vector<Case>& cases,
                                  const std::vector<CaseRecord>& records,
                                  const std::vector<Group>& groups) {
  std::string out;
  for (const auto& d : kSections) out += axis_section(d, s, cases, records, groups);
  return out;
}

}  // namespace bubbledem::study
