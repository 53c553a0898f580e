// Shards (--shard I/N) and `study merge`: one machine's files from 3 shards merged, whatever
// the order they ran or are listed in; helpers (the cases a shard's own start from) equal to
// the owning shard's records; merges that would miss or double a case, or mix studies,
// refused with nothing written; `study status`.
#include "shard_test_util.hpp"

#include <map>
#include <nlohmann/json.hpp>

using Catch::Matchers::Contains;
using cli_test::run_cli;
using namespace shard_test;

namespace {

// Runs shard I of N into base/I.
void run_shard(const fs::path& study, const fs::path& base, int i, int n, const char* jobs = "1") {
  cli_test::Run r = run_cli("study " + study.string() + " --shard " + std::to_string(i) + "/" +
                            std::to_string(n) + " --out " + (base / std::to_string(i)).string() +
                            " --jobs " + jobs);
  INFO(r.output);
  REQUIRE(r.code == 0);
}

std::string dirs_of(const fs::path& base, std::initializer_list<int> shards) {
  std::string s;
  for (int i : shards) s += " " + (base / std::to_string(i)).string();
  return s;
}

std::map<std::string, std::string> journal_records(const fs::path& dir) {
  std::map<std::string, std::string> m;
  std::ifstream in(dir / "journal.jsonl");
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    auto j = nlohmann::json::parse(line);
    m[j["id"].get<std::string>()] = j["record"].dump();
  }
  return m;
}

struct Fixture {
  fs::path study = small_study(), whole = fresh_dir("whole"), base = fresh_dir("three");
  Fixture() {
    cli_test::Run r = run_cli("study " + study.string() + " --out " + whole.string() + " --jobs 2");
    INFO(r.output);
    REQUIRE(r.code == 0);
    // Shards run in another order than their numbers, on different thread counts.
    run_shard(study, base, 2, 3, "2");
    run_shard(study, base, 0, 3);
    run_shard(study, base, 1, 3, "2");
  }
};

}  // namespace

TEST_CASE_METHOD(Fixture, "study shards: 3 shards merged in any order give one machine's files",
                 "[study][shard]") {
  fs::path merged = fresh_dir("merged"), reordered = fresh_dir("reordered");
  cli_test::Run m = run_cli("study merge" + dirs_of(base, {0, 1, 2}) + " --out " + merged.string());
  INFO(m.output);
  REQUIRE(m.code == 0);
  CHECK_THAT(m.output, Contains("merged 6 cases from 3 shards"));
  require_same_outputs(whole, merged);
  REQUIRE(run_cli("study merge" + dirs_of(base, {2, 0, 1}) + " --out " + reordered.string()).code == 0);
  require_same_outputs(whole, reordered);
  // The cross-case rule: a shard computes the cases its own start from (the sphere for shard
  // 1, posture 0 for shard 2) and gets the owner's record bit for bit.
  auto one = journal_records(whole), s1 = journal_records(base / "1"), s2 = journal_records(base / "2");
  CHECK(s1.size() == 4);  // postures 0, 3, 6 and the sphere
  CHECK(s2.size() == 4);  // the sphere, posture 9, the collision run and posture 0
  for (const auto* s : {&s1, &s2})
    for (const auto& [id, record] : *s) {
      INFO(id);
      CHECK(record == one.at(id));
    }
  // The merged directory is a finished study: rerunning it there redoes nothing.
  cli_test::Run again = run_cli("study " + study.string() + " --out " + merged.string());
  CHECK_THAT(again.output, Contains("6 cases (6 from the journal)"));
  require_same_outputs(whole, merged);
}

TEST_CASE_METHOD(Fixture, "study shards: 2 shards merged give one machine's files too", "[study][shard]") {
  fs::path two = fresh_dir("two"), merged = fresh_dir("merged2");
  run_shard(study, two, 1, 2);
  run_shard(study, two, 0, 2);
  REQUIRE(run_cli("study merge" + dirs_of(two, {0, 1}) + " --out " + merged.string()).code == 0);
  require_same_outputs(whole, merged);
}

TEST_CASE("study shards: a study file given by a relative path, merged from elsewhere",
          "[study][shard]") {
  // report.md names the study file as given; the merge (run from another directory) too.
  const std::string in_tests = std::string("cd ") + BUBBLEDEM_SOURCE_DIR + "/tests && " +
                               BUBBLEDEM_BINARY + " study data/shard_study.toml";
  fs::path whole = fresh_dir("rel_whole"), base = fresh_dir("rel_shards"), merged = fresh_dir("rel_merged");
  REQUIRE(shell(in_tests + " --out " + whole.string()).code == 0);
  for (int i : {0, 1})
    REQUIRE(shell(in_tests + " --shard " + std::to_string(i) + "/2 --out " +
                  (base / std::to_string(i)).string()).code == 0);
  cli_test::Run m = shell("cd / && " + std::string(BUBBLEDEM_BINARY) + " study merge" +
                          dirs_of(base, {0, 1}) + " --out " + merged.string());
  INFO(m.output);
  REQUIRE(m.code == 0);
  CHECK_THAT(read(merged / "report.md"), Contains("`data/shard_study.toml`"));
  require_same_outputs(whole, merged);
}

TEST_CASE_METHOD(Fixture, "study merge: a missing, doubled or foreign shard is refused, nothing written",
                 "[study][shard]") {
  fs::path out = fresh_dir("refused");
  auto refused = [&](const std::string& dirs, const std::string& message) {
    cli_test::Run r = run_cli("study merge" + dirs + " --out " + out.string());
    INFO(r.output);
    CHECK(r.code == 2);
    CHECK_THAT(r.output, Contains(message));
    CHECK_FALSE(fs::exists(out));
  };
  // Shard 2's directory not given: its three cases named.
  refused(dirs_of(base, {0, 1}), "3 of 6 cases missing");
  refused(dirs_of(base, {0, 1}), "sphere/theta_deg=55.4 (of shard 2/3, whose directory is not among those given)");
  // The same shard twice, and a whole run beside its shards.
  fs::copy(base / "1", base / "1b", fs::copy_options::recursive);
  refused(dirs_of(base, {0, 1, 2}) + " " + (base / "1b").string(), "are both shard 1/3");
  refused(dirs_of(base, {0, 1, 2}) + " " + whole.string(), "is doubled: in ");
  // A shard that has not finished: its journal's last record gone.
  fs::path j = base / "1b" / "journal.jsonl";
  std::string text = read(j);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(j, std::ios::binary | std::ios::trunc) << text;
  fs::remove_all(base / "1");
  refused(dirs_of(base, {0, 2}) + " " + (base / "1b").string(), "has not finished it: run that shard again");
  // A shard of another study (a different tolerance).
  fs::path other = fs::temp_directory_path() / ("bubbledem_shard_other_" + std::to_string(::getpid()) + ".toml");
  std::string text_other = read(study);
  text_other.replace(text_other.find("tolerance_um = 4"), 16, "tolerance_um = 5");
  std::ofstream(other) << text_other;
  fs::path foreign = fresh_dir("foreign");
  run_shard(other, foreign, 0, 3);
  refused(dirs_of(base, {2}) + " " + (base / "1b").string() + " " + (foreign / "0").string(),
          "a shard of a different study");
  // Not a study's directory at all.
  refused(" " + fs::temp_directory_path().string(), "shard.json: not found");
}

TEST_CASE_METHOD(Fixture, "study shards: a shard's journal is refused for another shard, and study status",
                 "[study][shard]") {
  cli_test::Run r = run_cli("study " + study.string() + " --shard 2/4 --out " + (base / "1").string());
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("this journal is of shard 1/3, not 2/4"));
  CHECK(run_cli("study " + study.string() + " --shard 3/3 --out /tmp/x").code != 0);
  cli_test::Run s = run_cli("study status" + dirs_of(base, {0, 1, 2}));
  INFO(s.output);
  REQUIRE(s.code == 0);
  CHECK_THAT(s.output, Contains("total: 6 of 6 cases done, 0 left, ready to merge"));
  CHECK_THAT(s.output, Contains("shard     1/3       3 done      0 left"));
}
