#include "bubbledem/study/study_runner.hpp"

#include <fmt/format.h>

#include "bubbledem/error.hpp"
#include "study/journal.hpp"
#include "bubbledem/study/progress.hpp"
#include "bubbledem/study/records.hpp"
#include "study/report.hpp"
#include "study/study_hash.hpp"
#include "bubbledem/study/study_tables.hpp"
#include "bubbledem/base/task_pool.hpp"
#include "bubbledem/base/files.hpp"
#include "bubbledem/io/run_writer.hpp"

namespace bubbledem::study {
namespace {

// Collision runs are sampled finely so the speed extrema between D and E are resolved.
constexpr double kCollisionRunSampleInterval_s = 1e-5;

std::string collision_dir(const CollisionRun& r) {
  return fmt::format("collision_runs/{}_theta{}_phi{}", r.shape, r.theta_deg, r.collision_angle_deg);
}

struct Context {
  const Study& s;
  const RunSettings& settings;
  std::vector<Case> cases;
  std::vector<CaseRecord> records;     // per case
  std::vector<CollisionRecord> runs;   // per collision run
  Journal journal;
  Progress progress;

  Context(const Study& study, const RunSettings& rs, std::vector<Case> cs)
      : s(study), settings(rs), cases(std::move(cs)), records(cases.size()),
        runs(study.collision_runs.size()), journal(rs.out + "/journal.jsonl", study.hash),
        progress(static_cast<int>(records.size() + runs.size()),
                 static_cast<int>(journal.done().size()), rs.terminal, rs.on_progress) {}

  // Cases, then collision runs.
  std::string id(size_t i) const {
    return i < cases.size() ? cases[i].id : "collision:" + s.collision_runs[i - cases.size()].id();
  }
  // Keeps what the journal will give back to a resumed study (the JSON round trip), so both
  // write the same bytes.
  void finish(size_t i, const nlohmann::json& record, const std::string& what) {
    nlohmann::json kept = round_trip(record);
    try {
      if (i < cases.size()) records[i] = case_record_from_json(kept);
      else runs[i - cases.size()] = collision_record_from_json(kept);
    } catch (const InputError& e) {  // JSON has no NaN or infinity: they come back as null
      throw SimulationError(id(i) + ": " + e.key() + " is not a finite number");
    }
    journal.append(id(i), kept);
    progress.case_done(what);
  }
  // A record from an earlier run's journal.
  void resume(size_t i, const nlohmann::json& record) {
    try {
      if (i < cases.size()) records[i] = case_record_from_json(record);
      else runs[i - cases.size()] = collision_record_from_json(record);
    } catch (const InputError& e) {
      throw InputError(InputSource{settings.out + "/journal.jsonl", 0, e.key()},
                       e.message() + " in the record of " + id(i) +
                           "; delete the journal to start the study afresh");
    }
  }
};

void run_case(Context& ctx, const Case& c) {
  CriticalOptions opts;
  if (c.guess_from) opts.guess_m = ctx.records[*c.guess_from].critical_offset_um * 1e-6;
  CriticalResult r = find_critical(c.params, ctx.s.shapes[c.shape], opts);
  ctx.finish(c.index, to_json(critical_record(r)),
             fmt::format("{}: phi_c {:.2f} deg", c.id, r.angle_deg));
}

void run_collision(Context& ctx, size_t k) {
  const CollisionRun& run = ctx.s.collision_runs[k];
  const Shape& shape = ctx.s.shapes[ctx.s.shape_index(run.shape)];
  Params p = collision_run_params(ctx.s, run);
  p.sample_interval_s = kCollisionRunSampleInterval_s;
  const Model m = compile(p, shape);
  SettledStart start = settle_freely(m);
  OffsetForAngle f = find_offset_for_angle(m, run.collision_angle_deg, start);
  RunSpec spec = run_spec(p);
  spec.x0_m = f.x0_m;
  TrajectoryResult r = run_trajectory(m, spec, nullptr, &start);
  r.wall_time_s = 0;  // output files must not depend on timing
  io::write_run(r, ctx.settings.out + "/" + collision_dir(run));
  ctx.finish(ctx.cases.size() + k, to_json(collision_record(f, r)), "collision run " + run.id());
}

std::vector<Task> make_tasks(Context& ctx) {
  std::vector<Task> tasks;
  for (const auto& c : ctx.cases) tasks.push_back({c.guess_from, false, [&ctx, &c] { run_case(ctx, c); }});
  for (size_t k = 0; k < ctx.s.collision_runs.size(); ++k)
    tasks.push_back({std::nullopt, false, [&ctx, k] { run_collision(ctx, k); }});
  for (size_t i = 0; i < tasks.size(); ++i) {
    auto it = ctx.journal.done().find(ctx.id(i));
    if (it == ctx.journal.done().end()) continue;
    ctx.resume(i, it->second);
    tasks[i].done = true;
  }
  return tasks;
}

void write_outputs(const Context& ctx) {
  const std::string& out = ctx.settings.out;
  auto groups = group_cases(ctx.s, ctx.cases, ctx.records);
  io::write_file_atomic(out + "/study.csv", study_csv(ctx.s, ctx.cases, ctx.records));
  io::write_file_atomic(out + "/summary.csv", summary_csv(ctx.s, groups));
  io::write_file_atomic(out + "/report.md",
                        study_report(ctx.s, ctx.cases, ctx.records, groups, ctx.runs));
}

}  // namespace

RunTotals run_study(const Study& s, const RunSettings& settings) {
  io::ensure_directory(settings.out);
  io::write_file_atomic(settings.out + "/study.json", resolved_study_json(s).dump(2) + "\n");
  Context ctx(s, settings, enumerate_cases(s));
  std::vector<Task> tasks = make_tasks(ctx);
  RunTotals totals{static_cast<int>(tasks.size()), 0, 0, 0};
  for (const auto& t : tasks) totals.resumed += t.done ? 1 : 0;
  run_tasks(tasks, settings.jobs);
  ctx.progress.finish();
  write_outputs(ctx);
  for (const auto& r : ctx.records) totals.trajectories += r.trajectories, totals.steps += r.steps;
  for (const auto& r : ctx.runs) totals.trajectories += r.trajectories, totals.steps += r.steps;
  return totals;
}

}  // namespace bubbledem::study
