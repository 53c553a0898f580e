// The typed study records (include/bubbledem/study/records.hpp) against the journal of a real
// (small) study: from the journal's JSON and back, byte for byte; a malformed record is an
// InputError naming the key; a resumed study refuses a journal with a broken record.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bubbledem/error.hpp"
#include "study/records.hpp"
#include "cli_runner.hpp"

using namespace bubbledem;
using Catch::Matchers::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// Two cases (the sphere scanned, so with transitions, and one irregular posture) and a
// collision run; coarse tolerances keep it to a few seconds.
constexpr const char* kStudy = R"([study]
name = "records"
shapes = ["sphere", "irregular-e"]
theta_deg = [55.4]
postures = [0]
[[study.collision_runs]]
shape = "sphere"
theta_deg = 55.4
collision_angle_deg = 30
[critical]
tolerance_um = 4
)";

struct SmallStudy {
  fs::path study, out;
  cli_test::Run run;
  std::vector<std::string> lines;  // the journal's, header first
};

const SmallStudy& small_study() {
  static const SmallStudy s = [] {
    SmallStudy r;
    r.study = fs::temp_directory_path() /
              ("bubbledem_records_" + std::to_string(::getpid()) + ".toml");
    std::ofstream(r.study) << kStudy;
    r.out = cli_test::fresh_dir("bubbledem_records_", "out");
    r.run = cli_test::run_cli("study " + r.study.string() + " --out " + r.out.string());
    std::ifstream in(r.out / "journal.jsonl");
    for (std::string l; std::getline(in, l);) r.lines.push_back(l);
    return r;
  }();
  return s;
}

// The record of the first journal entry whose id begins with `prefix`.
json record_of(const std::string& prefix) {
  const SmallStudy& s = small_study();
  INFO(s.run.output);
  REQUIRE(s.run.code == 0);
  for (size_t i = 1; i < s.lines.size(); ++i) {
    json e = json::parse(s.lines[i]);
    if (e.at("id").get<std::string>().rfind(prefix, 0) == 0) return e.at("record");
  }
  FAIL("no journal entry " << prefix);
  return nullptr;
}

// Parsing `j` after `edit` throws an InputError whose key is `key` and whose text has `message`.
template <class FromJson>
void check_refused(const json& good, FromJson from_json, const std::function<void(json&)>& edit,
                   const std::string& key, const std::string& message) {
  json j = good;
  edit(j);
  INFO(j.dump());
  try {
    from_json(j);
    FAIL("accepted");
  } catch (const InputError& e) {
    CHECK(e.key() == key);
    CHECK_THAT(e.what(), Contains(key) && Contains(message));
  }
}

}  // namespace

TEST_CASE("study records: the journal's JSON to the typed record and back, byte for byte",
          "[study][records]") {
  const SmallStudy& s = small_study();
  INFO(s.run.output);
  REQUIRE(s.run.code == 0);
  REQUIRE(s.lines.size() == 4);  // header, 2 cases, 1 collision run
  int cases = 0, runs = 0;
  for (size_t i = 1; i < s.lines.size(); ++i) {
    json e = json::parse(s.lines[i]);
    std::string id = e.at("id").get<std::string>();
    const json& j = e.at("record");
    bool run = id.rfind("collision:", 0) == 0;
    json back = run ? study::to_json(study::collision_record_from_json(j))
                    : study::to_json(study::case_record_from_json(j));
    INFO(id);
    CHECK(back == j);
    // The line as journaled: the record, and when it was ("at", Unix seconds).
    CHECK(json{{"id", id}, {"record", back}, {"at", e.at("at")}}.dump() == s.lines[i]);
    (run ? runs : cases) += 1;
  }
  CHECK(cases == 2);
  CHECK(runs == 1);
  study::CaseRecord sphere = study::case_record_from_json(record_of("sphere/"));
  CHECK_FALSE(sphere.transitions.empty());
  CHECK(sphere.critical_offset_um == sphere.transitions.back().offset_um);
  CHECK(sphere.monotonic == true);
  CHECK(sphere.events.stages_seen == 5);
}

TEST_CASE("study records: a malformed case record is refused, naming the key", "[study][records]") {
  const json good = record_of("sphere/");
  REQUIRE_FALSE(good.at("transitions").empty());
  auto refused = [&](const std::function<void(json&)>& edit, const std::string& key,
                     const std::string& message) {
    check_refused(good, study::case_record_from_json, edit, key, message);
  };
  refused([](json& j) { j.erase("critical_offset_um"); }, "critical_offset_um", "missing");
  refused([](json& j) { j["critical_angle_deg"] = "41.5"; }, "critical_angle_deg",
          "expected a number, got string");
  refused([](json& j) { j["t_E_ms"] = "soon"; }, "t_E_ms", "expected a number or null, got string");
  refused([](json& j) { j["steps"] = 1.5; }, "steps", "expected an integer, got number");
  refused([](json& j) { j["monotonic"] = 1; }, "monotonic", "expected true, false or null");
  refused([](json& j) { j["outcome"] = "sometimes"; }, "outcome",
          "'sometimes' is not one of bracketed, never_captured, always_captured");
  refused([](json& j) { j["bracket_um"] = json::array({1.0}); }, "bracket_um", "expected 2 values, got 1");
  refused([](json& j) { j["bracket_um"][1] = nullptr; }, "bracket_um[1]", "expected a number");
  refused([](json& j) { j["transitions"][0].erase("capture"); }, "transitions[0].capture", "missing");
  refused([](json& j) { j["transitions"][0]["capture"] = "maybe"; }, "transitions[0].capture",
          "'maybe' is not one of ends, begins");
  refused([](json& j) { j["transitions_um"][0] = j["transitions_um"][0].get<double>() + 1; },
          "transitions_um[0]", "differs from transitions[].offset_um");
  refused([](json& j) { j = json::array({j}); }, "", "expected an object, got array");
  // Nullable fields take null.
  json j = good;
  j["critical_induction_time_ms"] = nullptr;
  j["monotonic"] = nullptr;
  study::CaseRecord r = study::case_record_from_json(j);
  CHECK_FALSE(r.critical_induction_time_ms);
  CHECK_FALSE(r.monotonic);
  CHECK(study::to_json(r) == j);
}

TEST_CASE("study records: a malformed collision-run record is refused, naming the key",
          "[study][records]") {
  const json good = record_of("collision:");
  auto refused = [&](const std::function<void(json&)>& edit, const std::string& key,
                     const std::string& message) {
    check_refused(good, study::collision_record_from_json, edit, key, message);
  };
  refused([](json& j) { j["stage_durations_ms"].erase(0); }, "stage_durations_ms",
          "expected 5 values, got 4");
  refused([](json& j) { j["captured"] = "yes"; }, "captured", "expected true or false, got string");
  refused([](json& j) { j.erase("end_reason"); }, "end_reason", "missing");
  refused([](json& j) { j["end_reason"] = "stopped"; }, "end_reason",
          "'stopped' is not one of rest, passed, rose, time_limit, step_limit, E, D, numerical, "
          "collided");
  refused([](json& j) { j["speed_extrema_D_to_E_mm_s"] = json::array({json(1.0), json("x")}); },
          "speed_extrema_D_to_E_mm_s[1]", "expected a number, got string");
}

TEST_CASE("study: a journal with a broken record is refused on resume, naming key and case",
          "[study][records][cli]") {
  const SmallStudy& s = small_study();
  INFO(s.run.output);
  REQUIRE(s.run.code == 0);
  fs::path out = cli_test::fresh_dir("bubbledem_records_", "broken");
  fs::copy(s.out, out, fs::copy_options::recursive);
  std::vector<std::string> lines = s.lines;
  json e = json::parse(lines[1]);
  e["record"].erase("verrelli_induction_time_ms");
  lines[1] = e.dump();
  std::ofstream journal(out / "journal.jsonl", std::ios::trunc);
  for (const auto& l : lines) journal << l << "\n";
  journal.close();
  cli_test::Run r = cli_test::run_cli("study " + s.study.string() + " --out " + out.string());
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("journal.jsonl: verrelli_induction_time_ms: missing in the record of " +
                                e["id"].get<std::string>()));
  CHECK_THAT(r.output, Contains("delete the journal"));
}
