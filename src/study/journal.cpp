#include "study/journal.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "bubbledem/error.hpp"
#include "bubbledem/base/files.hpp"

namespace bubbledem::study {
namespace {

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream s(all);
  for (std::string l; std::getline(s, l);) lines.push_back(l);
  // A last line without its newline was torn by a kill: drop it.
  if (!all.empty() && all.back() != '\n' && !lines.empty()) lines.pop_back();
  return lines;
}

nlohmann::json header(const std::string& hash) {
  return {{"bubbledem_journal", 1}, {"study_hash", hash}};
}

}  // namespace

Journal::Journal(const std::string& path, const std::string& study_hash) : path_(path) {
  std::vector<std::string> lines = read_lines(path);
  std::string kept = header(study_hash).dump() + "\n";
  for (size_t i = 0; i < lines.size(); ++i) {
    nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    if (j.is_discarded()) {
      if (i + 1 == lines.size()) break;  // torn, though its newline made it
      throw InputError(path + ":" + std::to_string(i + 1) +
                       ": damaged journal line; delete the journal to start the study afresh");
    }
    if (i == 0) {
      if (j.value("study_hash", std::string()) != study_hash)
        throw InputError(path + ": this journal belongs to a different study (hash " +
                         j.value("study_hash", std::string("?")) + ", this study " + study_hash +
                         "); use another --out directory or delete the journal");
      continue;
    }
    done_[j.at("id").get<std::string>()] = j.at("record");
    kept += lines[i] + "\n";
  }
  io::write_file_atomic(path, kept);  // without any torn tail, so appends start on a new line
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw InputError(path + ": cannot open the journal for appending");
}

Journal::~Journal() {
  if (file_) std::fclose(file_);
}

void Journal::append(const std::string& id, const nlohmann::json& record) {
  std::string line = nlohmann::json{{"id", id}, {"record", record}}.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0 ||
      ::fsync(::fileno(file_)) != 0)
    throw InputError(path_ + ": cannot append to the journal (disk full?)");
  done_[id] = record;
}

}  // namespace bubbledem::study
