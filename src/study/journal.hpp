#pragma once
// The resume journal of a study: DIR/journal.jsonl, one JSON object a line, appended and
// fsync'ed as each case finishes. The first line names the study's hash (and the shard, for
// a shard of several); a journal of another study or shard is refused. A torn last line (a
// kill mid-write) is dropped on open. Each line: {"id", "record", "at" (Unix time, s)}.
#include <cstdio>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bubbledem::study {

struct JournalEntry {
  std::string id;
  nlohmann::json record;
  double at_s = 0;  // when it was journaled (0: not known)
};

struct JournalContents {
  std::string study_hash;  // "" if the file is absent or empty
  std::string shard;       // "I/N"; "0/1" for a whole study
  std::vector<JournalEntry> entries;
  std::vector<std::string> lines;  // the intact lines after the header, as read
};

// Reads a journal without changing it. Throws InputError if a line before the last is
// damaged. An absent file gives empty contents.
JournalContents read_journal(const std::string& path);

class Journal {
 public:
  // Opens (or creates) the journal at `path` for the study with this hash and this shard
  // ("0/1": the whole study). Throws InputError if the journal belongs to another study or
  // shard or is damaged before its last line.
  Journal(const std::string& path, const std::string& study_hash, const std::string& shard);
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

// The journal's first line.
nlohmann::json journal_header(const std::string& study_hash, const std::string& shard);

}  // namespace bubbledem::study
