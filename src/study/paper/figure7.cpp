#include "study/paper/figure7.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "study/paper/paper_reference.hpp"
#include "study/paper/paper_table.hpp"

namespace bubbledem::study::paper {
namespace {

const CollisionRecord* collision_record_for(const Study& s,
                                            const std::vector<CollisionRecord>& runs,
                                            const Figure7& f) {
  for (size_t i = 0; i < s.collision_runs.size(); ++i) {
    const CollisionRun& r = s.collision_runs[i];
    if (r.shape == f.shape && std::abs(r.theta_deg - 55.4) < 1e-9 &&
        std::abs(r.collision_angle_deg - f.phi_deg) < 1e-9)
      return runs[i].error.empty() ? &runs[i] : nullptr;
  }
  return nullptr;
}

std::string sequence(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : " → ") + fmt::format("{:.2f}", x);
  return out.empty() ? "n/a" : out;
}

std::string figure7_run(const Figure7& f, const CollisionRecord& r, bool with_sequence) {
  Table t;
  t.row("collision angle φ (°)", f.phi_deg, r.collision_angle_deg);
  t.row("speed at C (mm/s)", f.speed_C, r.events.speed_at_collision_mm_s);
  t.row("speed at D (mm/s)", f.speed_D, r.events.speed_at_D_mm_s);
  t.row("speed at E (mm/s)", f.speed_E, r.events.speed_at_E_mm_s);
  t.row("largest speed after C (mm/s)", f.max_speed, r.max_speed_after_C_mm_s);
  t.row("C–E (ms)", f.C_to_E_ms, r.induction_time_ms, 1);
  std::string text = fmt::format(
      "### {} at θ = 55.4°, φ = {}°\n\nx₀ = {:.3f} µm ({} trajectories to find it): {} ({}).\n\n",
      f.shape, f.phi_deg, r.x0_um, r.trajectories, r.captured ? "captured" : "not captured",
      end_reason_name(r.end_reason));
  text += t.text;
  text += fmt::format("\nOur largest speed after C is at a polar angle of {:.1f}° (the paper: near "
                      "the equator). Stage durations (ms), stages 1–5: ",
                      r.max_speed_polar_angle_deg);
  for (size_t i = 0; i < r.stage_durations_ms.size(); ++i) {
    const auto& d = r.stage_durations_ms[i];
    text += (i ? ", " : "") + (d ? fmt::format("{:.2f}", *d) : std::string("n/a"));
  }
  text += ".\n";
  if (with_sequence)
    text += fmt::format("\nSpeed extrema between D and E (mm/s): paper 12.93 → {} ; ours {}.\n",
                        sequence({kFig7E_DtoE.begin(), kFig7E_DtoE.end()}),
                        sequence(r.speed_extrema_D_to_E_mm_s));
  if (!r.captured)
    text += "\nIn our model this collision angle lies beyond the critical one, so the film does "
            "not rupture: there is no D or E, and the paper's stages 4–5 cannot be compared.\n";
  return text + "\n";
}

// The case of a Figure 7 shape at θ = 55.4°, its first posture (and the first value of every
// further axis); nullptr if the study has none.
const Case* analogue_case(const Study& s, const std::vector<Case>& cases, const Figure7& f) {
  size_t posture = s.axis_index("posture");
  for (const auto& c : cases) {
    if (c.labels[0] != f.shape ||
        std::abs(c.params.contact_angle_rad * 180 / std::numbers::pi - 55.4) > 1e-9)
      continue;
    bool first_posture = posture >= s.axes.size() || c.labels[posture].empty() ||
                         c.labels[posture] == s.axes[posture].labels.front();
    if (first_posture && s.at_first_values(c.labels)) return &c;
  }
  return nullptr;
}

// Our own critical trajectory for a Figure 7 shape (first posture), for comparison.
std::string critical_analogue(const Study& s, const std::vector<Case>& cases,
                              const std::vector<CaseRecord>& records, const Figure7& f) {
  const Case* c = analogue_case(s, cases, f);
  if (!c || !records[c->index].error.empty()) return "";
  const CaseRecord& r = records[c->index];
  const EventRecord& e = r.events;
  Table t;
  t.row("collision angle φ (°): paper's run vs our φ_c", f.phi_deg, r.critical_angle_deg);
  t.row("speed at C (mm/s)", f.speed_C, e.speed_at_collision_mm_s);
  t.row("speed at D (mm/s)", f.speed_D, e.speed_at_D_mm_s);
  t.row("speed at E (mm/s)", f.speed_E, e.speed_at_E_mm_s);
  t.row("C–E (ms)", f.C_to_E_ms, r.critical_induction_time_ms, 1);
  return fmt::format("Our nearest captured run is the critical trajectory of case `{}` (φ_c = {:.2f}°); "
                     "its C–D {} ms and D–E {} ms:\n\n{}\n",
                     c->id, r.critical_angle_deg, cell(minus(e.t_D_ms, e.t_C_ms), 1),
                     cell(minus(e.t_E_ms, e.t_D_ms), 2), t.text);
}

}  // namespace

std::string figure7_section(const Study& s, const std::vector<Case>& cases,
                            const std::vector<CaseRecord>& records,
                            const std::vector<CollisionRecord>& runs) {
  std::string text = "## Figure 7: single runs at the paper's collision angles\n\n"
                     "Found with the collision-angle finder (`simulate --collision-angle-deg`), "
                     "then run to rest, sampled every 10 µs.\n\n";
  bool any = false;
  for (const auto* f : {&kFig7Sphere, &kFig7E})
    if (const CollisionRecord* r = collision_record_for(s, runs, *f)) {
      text += figure7_run(*f, *r, f == &kFig7E);
      if (!r->captured) text += critical_analogue(s, cases, records, *f);
      any = true;
    }
  if (!any) text += "Not in this study (add them as [[study.collision_runs]]).\n\n";
  return text + "The paper notes its Figure 7 durations do not match its own speeds and bubble "
                "size (docs/model.md section 9, item 10).\n\n";
}

}  // namespace bubbledem::study::paper
