#pragma once
// A shard's output directory as merge and status read it: shard.json and the journal.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bubbledem/study/shard.hpp"
#include "study/journal.hpp"

namespace bubbledem::study {

struct ShardDir {
  std::string dir;
  std::string study_hash, study_file, study_file_absolute, study_name;
  Shard shard;
  std::vector<std::string> cases;  // its own, in task order
  JournalContents journal;
};

// Throws InputError naming the directory if it is not a study's output directory.
ShardDir read_shard_dir(const std::string& dir);

// Whether the id is one of this shard's own.
inline bool owns(const ShardDir& d, const std::string& id) {
  return shard_of(id, d.shard.count) == d.shard.index;
}

}  // namespace bubbledem::study
