#include "study/shard_dir.hpp"

#include <filesystem>
#include <fstream>

#include "bubbledem/error.hpp"

namespace bubbledem::study {
namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": not found; give the --out directory of `bubbledem study FILE "
                            "--shard I/N` (or of a whole study)");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != "bubbledem-shard-1")
    throw InputError(path + ": not a shard file (format bubbledem-shard-1)");
  return j;
}

}  // namespace

ShardDir read_shard_dir(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": no such directory");
  const std::string file = dir + "/shard.json";
  nlohmann::json j = read_json(file);
  ShardDir d;
  d.dir = dir;
  try {
    d.study_hash = j.at("study_hash").get<std::string>();
    d.study_file = j.at("study_file").get<std::string>();
    d.study_file_absolute = j.value("study_file_absolute", d.study_file);
    d.study_name = j.value("study_name", std::string());
    d.shard = {j.at("shard").get<int>(), j.at("shards").get<int>()};
    d.cases = j.at("cases").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": damaged shard file (" + e.what() + ")");
  }
  d.journal = read_journal(dir + "/journal.jsonl");
  if (!d.journal.study_hash.empty() &&
      (d.journal.study_hash != d.study_hash || d.journal.shard != d.shard.text()))
    throw InputError(dir + "/journal.jsonl: of study " + d.journal.study_hash + " shard " +
                     d.journal.shard + ", but shard.json says study " + d.study_hash +
                     " shard " + d.shard.text());
  return d;
}

}  // namespace bubbledem::study
