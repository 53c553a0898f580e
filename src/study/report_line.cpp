#include "study/report_line.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace bubbledem::study {
namespace {

constexpr const char* kIntro =
    "The search scans the release offset x₀ every `critical.scan_step_um` and bisects every "
    "change between captured and not captured to `critical.tolerance_um` (docs/study.md). A "
    "posture is *monotonic* when it is captured exactly on [0, R_c], as the paper's "
    "P_cap = (R_c/R_b)² assumes; otherwise the captured area fraction "
    "∫c(x₀) 2πx₀ dx₀ / (πR_b²) (P_cap in this report) and (R_c/R_b)², R_c the outermost "
    "captured offset, differ. An interval of capture (or of no capture) narrower than the scan "
    "step can be missed.\n\n";

std::string table(const Study& s, const std::vector<Group>& groups) {
  std::string t =
      "| shape | θ (°) | postures | non-monotonic | P_cap (%) | (R_c/R_b)² (%) | "
      "mean difference (points) | largest difference (points) |\n"
      "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const auto& g : groups)
    t += fmt::format("| {} | {} | {} | {} | {:.2f} | {:.2f} | {:+.2f} | {:.2f} |\n",
                     group_name(s, g), g.theta_deg, g.capture_percent.n, g.non_monotonic,
                     g.capture_percent.mean, g.capture_outer_percent.mean,
                     g.capture_percent.mean - g.capture_outer_percent.mean,
                     g.max_capture_gap_percent);
  return t + "\n";
}

// Totals per value of the further axes (film model, ...): "paper: 0 of 219".
std::string totals(const Study& s, const std::vector<Group>& groups) {
  std::map<std::string, std::pair<int, int>> by;  // name without the shape -> (non-monotonic, n)
  std::vector<std::string> order;
  for (const auto& g : groups) {
    std::string n = group_name(s, g);
    n = n == g.labels[0] ? "all" : n.substr(g.labels[0].size() + 3);
    if (!by.count(n)) order.push_back(n);
    by[n].first += g.non_monotonic, by[n].second += g.capture_percent.n;
  }
  std::string out;
  for (const auto& n : order)
    out += fmt::format("{}{}: {} of {} cases non-monotonic", out.empty() ? "" : "; ",
                       n == "all" ? "all cases" : n, by[n].first, by[n].second);
  return out + ".\n\n";
}

}  // namespace

std::string release_line_section(const Study& s, const std::vector<Group>& groups) {
  std::string head = "## Capture along the release line\n\n";
  bool checked = std::all_of(groups.begin(), groups.end(), [](const Group& g) {
    return g.monotonic_checked == g.capture_percent.n;
  });
  if (!checked)
    return head + "Not checked: `critical.scan_step_um = 0` bisects once, assuming capture holds "
                  "exactly on [0, R_c] (the paper's assumption).\n\n";
  return head + kIntro + totals(s, groups) + table(s, groups);
}

}  // namespace bubbledem::study
