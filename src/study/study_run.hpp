#pragma once
// What the thread pool (study_runner.cpp), the MPI ranks (mpi_runner.cpp) and the merge of
// shards (study_merge.cpp) share: the tasks of a study (its cases, then its collision runs),
// what one task computes, and the files written from the records.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/base/files.hpp"
#include "bubbledem/study/progress.hpp"
#include "study/records.hpp"
#include "bubbledem/study/shard.hpp"
#include "bubbledem/study/study.hpp"
#include "bubbledem/study/study_runner.hpp"
#include "study/journal.hpp"

namespace bubbledem::study {

// The records of every task, in task order: cases, then collision runs.
struct Tables {
  const Study& s;
  std::vector<Case> cases;
  std::vector<CaseRecord> records;    // per case
  std::vector<CollisionRecord> runs;  // per collision run
  explicit Tables(const Study& study);
  size_t size() const { return cases.size() + runs.size(); }
  bool is_case(size_t i) const { return i < cases.size(); }
  std::string id(size_t i) const;  // the case id, or "collision:" + the run's id
  // Throws InputError (key: the field) if the record does not parse.
  void set(size_t i, const nlohmann::json& record);
};

// The tasks a shard computes: its own, and those its own start from (Case::guess_from).
std::vector<bool> needed_tasks(const Tables& t, const Shard& shard);

// What one task computes: its record (the journal's JSON, before the round trip).
nlohmann::json compute_case(const Study& s, const Case& c, std::optional<double> guess_m);
// Also writes the run's files under out/collision_runs/.
nlohmann::json compute_collision(const Study& s, size_t k, const std::string& out);
std::string collision_dir(const CollisionRun& r);  // relative to the output directory

// Creates the output directory, takes its lock (one study at a time) and removes what killed
// writers left (temporary files).
io::DirectoryLock lock_output(const std::string& out);

// study.json, shard.json; study.csv, summary.csv and report.md from complete records.
void write_study_json(const Study& s, const std::string& out);
void write_shard_file(const Tables& t, const Shard& shard, const std::string& out);
void write_tables(const Tables& t, const std::string& out);

// A run in progress: the journal, the progress display, what is left.
struct Context {
  Tables t;
  const RunSettings& settings;
  Journal journal;
  std::vector<bool> needed;
  std::vector<char> done;  // char, not bool: threads set their own entries
  std::unique_ptr<Progress> progress;
  RunTotals totals;

  // Reads the journal: done[i] for tasks journaled by an earlier run (or not needed).
  Context(const Study& s, const RunSettings& rs);
  // The guess a case's bracket starts from (the R_c of Case::guess_from, as journaled).
  std::optional<double> guess(const Case& c) const;
  // Keeps what the journal will give back to a resumed study (the JSON round trip), so both
  // write the same bytes. Not thread-safe for the same i; the journal append is.
  void finish(size_t i, const nlohmann::json& record, const std::string& what);
  // After every task: the tables (a whole study) and the totals.
  RunTotals close();
};

}  // namespace bubbledem::study
