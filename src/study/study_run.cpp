#include "study/study_run.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "bubbledem/base/files.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/io/run_writer.hpp"
#include "study/study_tables.hpp"
#include "study/report.hpp"
#include "study/study_hash.hpp"

namespace bubbledem::study {
namespace {

// Collision runs are sampled finely so the speed extrema between D and E are resolved.
constexpr double kCollisionRunSampleInterval_s = 1e-5;

// A run at a wanted collision angle; its files under out/collision_runs/.
nlohmann::json run_collision(const Study& s, size_t k, const std::string& out) {
  const CollisionRun& run = s.collision_runs[k];
  const Shape& shape = s.shapes[s.shape_index(run.shape)];
  Params p = collision_run_params(s, run);
  p.sample_interval_s = kCollisionRunSampleInterval_s;
  const Model m = compile(p, shape);
  SettledStart start = settle_freely(m);
  OffsetForAngle f = find_offset_for_angle(m, run.collision_angle_deg, start);
  RunSpec spec = run_spec(p);
  spec.x0_m = f.x0_m;
  spec.offset_prefix_rows = true;
  TrajectoryResult r = run_trajectory(m, spec, nullptr, &start);
  r.wall_time_s = 0;  // output files must not depend on timing
  io::write_run(r, out + "/" + collision_dir(run));  // with its last good state, if it failed
  if (r.end_reason == EndReason::numerical) throw SimulationError(r.error);
  return to_json(collision_record(f, r));
}

}  // namespace

Tables::Tables(const Study& study)
    : s(study), cases(enumerate_cases(study)), records(cases.size()),
      runs(study.collision_runs.size()) {}

std::string Tables::id(size_t i) const {
  return is_case(i) ? cases[i].id : "collision:" + s.collision_runs[i - cases.size()].id();
}

void Tables::set(size_t i, const nlohmann::json& record) {
  if (is_case(i)) records[i] = case_record_from_json(record);
  else runs[i - cases.size()] = collision_record_from_json(record);
}

std::vector<bool> needed_tasks(const Tables& t, const Shard& shard) {
  std::vector<bool> needed(t.size(), false);
  for (size_t i = 0; i < t.size(); ++i) {
    if (shard_of(t.id(i), shard.count) != shard.index) continue;
    needed[i] = true;
    // The chain a case's bracket starts from (at most two links: posture 0, the sphere).
    for (auto g = t.is_case(i) ? t.cases[i].guess_from : std::nullopt; g;
         g = t.cases[*g].guess_from)
      needed[*g] = true;
  }
  return needed;
}

nlohmann::json compute_case(const Study& s, const Case& c, std::optional<double> guess_m) {
  CriticalOptions opts;
  opts.guess_m = guess_m;
  try {
    const Shape& at_base = s.shapes[c.shape];
    if (c.params.particle_diameter_m == s.base.particle_diameter_m)
      return to_json(critical_record(find_critical(c.params, at_base, opts)));
    // A particle_diameters_um axis: the shape scaled to this case's volume-equivalent diameter.
    const Shape sized = resolve_shape(s.axes[0].labels[c.shape], c.params.particle_diameter_m);
    return to_json(critical_record(find_critical(c.params, sized, opts)));
  } catch (const SimulationError& e) {  // a numerical fault: the case fails, the study goes on
    return failed_record(e.what());
  }
}

std::string collision_dir(const CollisionRun& r) {
  return fmt::format("collision_runs/{}_theta{}_phi{}", r.shape, r.theta_deg, r.collision_angle_deg);
}

nlohmann::json compute_collision(const Study& s, size_t k, const std::string& out) {
  try {
    return run_collision(s, k, out);
  } catch (const SimulationError& e) {
    return failed_record(e.what());
  }
}

io::DirectoryLock lock_output(const std::string& out) {
  io::ensure_directory(out);
  io::DirectoryLock lock(out);
  io::remove_stale_temporaries(out);
  return lock;
}

void write_study_json(const Study& s, const std::string& out) {
  io::write_file_atomic(out + "/study.json", resolved_study_json(s).dump(2) + "\n");
}

void write_shard_file(const Tables& t, const Shard& shard, const std::string& out) {
  nlohmann::json ids = nlohmann::json::array();
  for (size_t i = 0; i < t.size(); ++i)
    if (shard_of(t.id(i), shard.count) == shard.index) ids.push_back(t.id(i));
  nlohmann::json j = {{"format", "bubbledem-shard-1"},
                      {"study_hash", t.s.hash},
                      {"study_file", t.s.file},  // as given: the report names it so
                      {"study_file_absolute",
                       std::filesystem::absolute(t.s.file).lexically_normal().string()},
                      {"study_name", t.s.name},
                      {"shard", shard.index},
                      {"shards", shard.count},
                      {"cases", ids}};
  io::write_file_atomic(out + "/shard.json", j.dump(1) + "\n");
}

void write_tables(const Tables& t, const std::string& out) {
  auto groups = group_cases(t.s, t.cases, t.records);
  io::write_file_atomic(out + "/study.csv", study_csv(t.s, t.cases, t.records));
  io::write_file_atomic(out + "/summary.csv", summary_csv(t.s, groups));
  io::write_file_atomic(out + "/report.md", study_report(t.s, t.cases, t.records, groups, t.runs));
}

}  // namespace bubbledem::study
