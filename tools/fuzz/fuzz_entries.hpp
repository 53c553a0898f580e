#pragma once
// The readers each fuzz target feeds, one function a target, shared by the libFuzzer harnesses
// (fuzz_TARGET.cpp) and the regression test that replays the inputs they found
// (tests/fuzz/test_fuzz_inputs.cpp, inputs in tests/data/fuzz/TARGET/). Each throws
// bubbledem::InputError for bad input; anything else escaping (or a crash) is a bug.
#include <filesystem>
#include <string>
#include <string_view>

#include "bubbledem/config.hpp"
#include "bubbledem/params.hpp"
#include "bubbledem/render/run_data.hpp"
#include "bubbledem/shape.hpp"
#include "study/records.hpp"
#include "bubbledem/study/study.hpp"
#include "fuzz_support.hpp"
#include "study/journal.hpp"

namespace fuzz {

// `config`: an experiment file, then --set assignments, as `simulate` reads them. Input: the
// TOML text, then optionally a line "#--set" followed by one assignment a line.
inline void feed_config(std::string_view input) {
  auto parts = split(input, "\n#--set\n", 2);
  std::string path = write_file(scratch_dir() + "/experiment.toml", parts[0]);
  bubbledem::Params p;
  bubbledem::apply_experiment_file(p, path);
  if (parts.size() > 1)
    for (auto line : split(parts[1], "\n", 64)) bubbledem::apply_setting(p, std::string(line));
  bubbledem::validate(p);
  (void)bubbledem::params_to_toml(p);  // what `simulate` writes next to its outputs
  (void)bubbledem::params_to_json(p).dump();
}

// `study`: a study file through load_study and the case enumeration, as `bubbledem study`
// reads it before running anything.
inline void feed_study(std::string_view input) {
  std::string path = write_file(scratch_dir() + "/study.toml", input);
  bubbledem::study::Study s = bubbledem::study::load_study(path);
  for (const auto& c : bubbledem::study::enumerate_cases(s)) (void)c.id.size();
  for (const auto& r : s.collision_runs) (void)bubbledem::study::collision_run_params(s, r);
}

// `mesh`: a mesh file through the real loader (assimp), the convex hull and the principal
// frame. Input: one byte choosing the format (OBJ, STL, PLY by its value mod 3), then the file.
inline void feed_mesh(std::string_view input) {
  if (input.empty()) return;
  static const char* const kExtensions[] = {".obj", ".stl", ".ply"};
  std::string path = scratch_dir() + "/mesh" + kExtensions[static_cast<unsigned char>(input[0]) % 3];
  write_file(path, input.substr(1));
  bubbledem::Shape s = bubbledem::load_mesh_shape(path, 1e-3);
  (void)s.sphericity();
}

// `journal`: a study's resume from an arbitrary DIR/journal.jsonl: the journal opened for the
// study of hash d6b64dd5e160843c (the seed corpus's), every record read back as run_study does.
inline void feed_journal(std::string_view input) {
  std::string path = write_file(scratch_dir() + "/journal.jsonl", input);
  bubbledem::study::Journal journal(path, "d6b64dd5e160843c", "0/1");
  for (const auto& [id, record] : journal.done()) {
    if (id.rfind("collision:", 0) == 0) (void)bubbledem::study::collision_record_from_json(record);
    else (void)bubbledem::study::case_record_from_json(record);
  }
}

// `run`: render's run-directory reader (load_run). Input: trajectory.csv, summary.json and
// experiment.toml, each after a line "#==== NAME" (a file not given is missing).
inline void feed_run(std::string_view input) {
  static const char* const kFiles[] = {"trajectory.csv", "summary.json", "experiment.toml"};
  const std::string dir = scratch_dir() + "/run";
  std::filesystem::create_directories(dir);
  for (const char* f : kFiles) std::filesystem::remove(dir + "/" + f);
  auto parts = split(input, "#==== ", 4);
  for (size_t i = 1; i < parts.size(); ++i) {  // parts[0]: anything before the first file
    size_t eol = parts[i].find('\n');
    if (eol == std::string_view::npos) continue;
    std::string name(parts[i].substr(0, eol));
    for (const char* f : kFiles)
      if (name == f) write_file(dir + "/" + name, parts[i].substr(eol + 1));
  }
  bubbledem::render::RunData r = bubbledem::render::load_run(dir);
  (void)(r.t_last() - r.t_first());
}

}  // namespace fuzz
