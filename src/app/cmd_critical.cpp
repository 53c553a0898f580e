// `bubbledem critical`: the critical release offset, angle, capture probability and induction
// time of one shape at one contact angle, for one posture or all (docs/model.md section 6).
#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/run/critical.hpp"
#include "bubbledem/study/records.hpp"
#include "bubbledem/study/study_tables.hpp"
#include "bubbledem/base/task_pool.hpp"
#include "bubbledem/geometry/postures.hpp"
#include "bubbledem/base/files.hpp"
#include "bubbledem/io/run_writer.hpp"

namespace bubbledem::app {
namespace {

struct CriticalCli {
  RunOptions run;
  std::string posture = "";
  int jobs = 0;
};

std::vector<int> postures_of(const std::string& text, const Shape& shape, const Params& p) {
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

struct Found {
  int posture;
  CriticalResult result;
};

// Without a scan (critical.scan_step_um = 0), posture k > first starts from the first
// posture's R_c (the study's rule), so the answers do not depend on --jobs.
std::vector<Found> search(const Params& base, const Shape& shape, const std::vector<int>& postures,
                          int jobs) {
  std::vector<Found> found(postures.size());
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

// The quantities averaged over the postures, by their keys in critical.json (empty: tau_c of
// a run that never reached E).
std::vector<std::pair<std::string, std::optional<double>>> averaged(const study::CaseRecord& r) {
  return {{"critical_offset_um", r.critical_offset_um},
          {"critical_angle_deg", r.critical_angle_deg},
          {"capture_probability", r.capture_probability},
          {"capture_probability_outer", r.capture_probability_outer},
          {"critical_induction_time_ms", r.critical_induction_time_ms},
          {"verrelli_induction_time_ms", r.verrelli_induction_time_ms}};
}

nlohmann::json mean_and_std(const std::vector<study::CaseRecord>& records, bool want_std) {
  std::map<std::string, std::vector<double>> values;
  for (const auto& r : records)
    for (const auto& [key, x] : averaged(r)) {
      std::vector<double>& v = values[key];
      if (x) v.push_back(*x);
    }
  nlohmann::json out;
  for (const auto& [key, v] : values) {
    study::Stat s = study::stat_of(v);
    out[key] = want_std ? s.std : s.mean;
  }
  return out;
}

nlohmann::json critical_json(const Params& p, const Shape& shape, const std::vector<Found>& found) {
  nlohmann::json j, per = nlohmann::json::array();
  std::vector<study::CaseRecord> records;
  long trajectories = 0;
  for (const auto& f : found) {
    records.push_back(study::critical_record(f.result));
    nlohmann::json r = study::to_json(records.back());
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

std::string transitions_text(const CriticalResult& c) {
  if (!c.monotonic) return "monotonic assumed (no scan)";
  std::string t;
  for (const auto& x : c.transitions) t += fmt::format("{}{:.2f}", t.empty() ? "" : ", ", x.offset_m * 1e6);
  return fmt::format("{}, transitions [{}] um", *c.monotonic ? "monotonic" : "NOT monotonic", t);
}

void print(const Found& f, const Shape& shape) {
  const CriticalResult& c = f.result;
  std::printf("%s%s: R_c %.3f um (bracket %.3f..%.3f), phi_c %.3f deg, P_cap %.2f %% "
              "((R_c/R_b)^2 %.2f %%), tau_c %s (Verrelli %.1f ms), %s, %d trajectories\n",
              shape.name.c_str(), shape.is_sphere ? "" : fmt::format(" posture {}", f.posture).c_str(),
              c.offset_m * 1e6, c.bracket_lo_m * 1e6, c.bracket_hi_m * 1e6, c.angle_deg,
              c.capture_probability * 100, c.capture_probability_outer * 100,
              c.induction_time_s ? fmt::format("{:.1f} ms", *c.induction_time_s * 1e3).c_str() : "-",
              c.verrelli_time_s * 1e3, transitions_text(c).c_str(), c.trajectories);
}

void run(const CriticalCli& cli) {
  Params p = cli.run.resolve();
  Shape shape = resolve_shape(p.shape, p.particle_diameter_m);
  std::vector<int> postures = postures_of(cli.posture, shape, p);
  std::vector<Found> found = search(p, shape, postures, cli.jobs > 0 ? cli.jobs : hardware_jobs());
  const std::string& out = cli.run.out;
  io::ensure_directory(out);
  for (const auto& f : found) {
    print(f, shape);
    io::write_run(f.result.at_critical, found.size() == 1 ? out + "/at_critical"
                                                          : fmt::format("{}/at_critical/posture_{}", out, f.posture));
  }
  io::write_file_atomic(out + "/critical.json", critical_json(p, shape, found).dump(2) + "\n");
  std::printf("wrote %s/critical.json and %s/at_critical/\n", out.c_str(), out.c_str());
}

}  // namespace

void register_critical_command(CLI::App& app) {
  auto cli = std::make_shared<CriticalCli>();
  auto* cmd = app.add_subcommand(
      "critical", "critical release offset R_c (um, the outermost captured x0), collision angle "
                  "phi_c (deg), capture probability (the captured area fraction along the "
                  "release line, and the paper's (R_c/R_b)^2), every capture transition (um) "
                  "and induction time tau_c (ms)");
  cli->run.add_to(*cmd);
  cmd->remove_option(cmd->get_option("--posture"));
  cmd->remove_option(cmd->get_option("--x0-um"));  // x0 is what the search finds
  cmd->add_option("--posture", cli->posture,
                  "release posture: an index 0..11, or \"all\" for the 12 postures with mean and "
                  "standard deviation (ignored for the sphere)");
  cmd->add_option("--jobs", cli->jobs, "worker threads for --posture all (default 0: all hardware "
                                       "threads; results do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", cli->run.out, "output directory: critical.json and at_critical/ "
                                         "(the run at R_c, as simulate writes it)")
      ->required();
  cmd->callback([cli]() { run(*cli); });
}

}  // namespace bubbledem::app
