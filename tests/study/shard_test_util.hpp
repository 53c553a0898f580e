#pragma once
// What the shard, merge and MPI tests share: a small study with a dependency chain (the
// postures start from posture 0, posture 0 from the sphere), running commands, comparing
// output directories byte for byte.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace shard_test {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("bubbledem_shard_", name); }

inline std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// tests/data/shard_study.toml: five cases with a chain of guesses and a collision run.
inline fs::path small_study() {
  return fs::path(BUBBLEDEM_SOURCE_DIR) / "tests" / "data" / "shard_study.toml";
}

// Runs a shell command; stdout and stderr together.
inline cli_test::Run shell(const std::string& cmd) {
  cli_test::Run r{0, ""};
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) r.output.append(buf, n);
  r.code = WEXITSTATUS(pclose(pipe));
  return r;
}

// Every file of `a` the same bytes in `b`: the tables, study.json and each collision run's
// files. (Journals and shard.json are allowed to differ: time stamps, shard.)
inline void require_same_outputs(const fs::path& a, const fs::path& b) {
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    if (rel == "journal.jsonl" || rel == "shard.json") continue;
    INFO(rel.string());
    REQUIRE(fs::exists(b / rel));
    CHECK(read(a / rel) == read(b / rel));
    ++compared;
  }
  CHECK(compared >= 5);  // study.csv, summary.csv, report.md, study.json, a collision run's
}

}  // namespace shard_test
