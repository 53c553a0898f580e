#pragma once
// Output written atomically as a whole: files go to a hidden sibling directory, and commit()
// moves them into place (one rename when the target does not exist yet, else one rename per
// file). If commit() is never reached (an error), the staging directory is removed.
#include <string>

namespace bubbledem::render {

class StagingDir {
 public:
  explicit StagingDir(const std::string& target);
  ~StagingDir();
  StagingDir(const StagingDir&) = delete;
  StagingDir& operator=(const StagingDir&) = delete;

  const std::string& path() const { return staging_; }
  std::string file(const std::string& name) const { return staging_ + "/" + name; }
  void commit();

 private:
  std::string target_, staging_;
  bool committed_ = false;
};

}  // namespace bubbledem::render
