#pragma once
// The resume journal of a study: DIR/journal.jsonl, one JSON object a line, appended and
// fsync'ed as each case finishes. The first line names the study's hash; a journal of
// another study is refused. A torn last line (a kill mid-write) is dropped on open.
#include <cstdio>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

namespace bubbledem::study {

class Journal {
 public:
  // Opens (or creates) the journal at `path` for the study with this hash. Throws InputError
  // if the journal belongs to another study or is damaged before its last line.
  Journal(const std::string& path, const std::string& study_hash);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  // The records of the cases finished by earlier runs, by case id.
  const std::map<std::string, nlohmann::json>& done() const { return done_; }
  // Appends one record and makes it durable (fsync) before returning. Thread-safe.
  void append(const std::string& id, const nlohmann::json& record);

 private:
  std::string path_;
  std::map<std::string, nlohmann::json> done_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

}  // namespace bubbledem::study
