// `bubbledem study STUDY.toml --out DIR [--jobs N]`: the paper's study (docs/model.md section 6).
#include <chrono>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/study/progress.hpp"
#include "bubbledem/study/study_runner.hpp"
#include "bubbledem/base/task_pool.hpp"

namespace bubbledem::app {
namespace {

struct StudyOptions {
  std::string file, out;
  int jobs = 0;
};

void run(const StudyOptions& o) {
  study::Study s = study::load_study(o.file);  // every check before anything is written
  study::RunSettings rs{o.out, o.jobs > 0 ? o.jobs : hardware_jobs(),
                        study::stderr_is_terminal(), {}};
  auto t0 = std::chrono::steady_clock::now();
  study::RunTotals t = study::run_study(s, rs);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("study %s: %d cases (%d from the journal), %ld trajectories, %ld steps, "
              "%.1f s wall time on %d jobs\n",
              s.name.c_str(), t.cases, t.resumed, t.trajectories, t.steps, wall, rs.jobs);
  std::printf("wrote %s/study.csv, summary.csv, report.md (see %s/report.md)\n", o.out.c_str(),
              o.out.c_str());
}

}  // namespace

void register_study_command(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  auto* cmd = app.add_subcommand(
      "study", "run a study file: critical offset R_c (um), angle phi_c (deg), capture "
               "probability and induction time tau_c (ms) for every shape x angle x posture");
  cmd->add_option("study", o->file, "study file (TOML): a [study] table (shapes, theta_deg, "
                                    "postures, collision_runs) over experiment keys")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output directory: study.csv, summary.csv, report.md, "
                                   "journal.jsonl (rerun the same command to resume)")
      ->required();
  cmd->add_option("--jobs", o->jobs, "worker threads (default 0: all hardware threads)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([o]() { run(*o); });
}

}  // namespace bubbledem::app
