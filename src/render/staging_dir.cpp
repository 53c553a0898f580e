#include "render/staging_dir.hpp"

#include <unistd.h>

#include <filesystem>

#include "bubbledem/error.hpp"

namespace bubbledem::render {
namespace fs = std::filesystem;

StagingDir::StagingDir(const std::string& target) : target_(target) {
  fs::path t = fs::absolute(target).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  std::error_code ec;
  fs::create_directories(t.parent_path(), ec);
  std::string hidden = ".";  // built by appending: GCC 12 warns (falsely) on "." + string
  hidden += t.filename().string();
  hidden += ".tmp.";
  hidden += std::to_string(::getpid());
  staging_ = (t.parent_path() / hidden).string();
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec) || ec)
    throw InputError(target + ": cannot create the output directory" +
                     (ec ? ": " + ec.message() : std::string()));
}

StagingDir::~StagingDir() {
  std::error_code ec;
  if (!committed_) fs::remove_all(staging_, ec);
}

void StagingDir::commit() {
  std::error_code ec;
  if (!fs::exists(target_)) {
    fs::rename(staging_, target_, ec);
    if (ec) throw InputError(target_ + ": cannot move the output into place: " + ec.message());
  } else {
    if (!fs::is_directory(target_)) throw InputError(target_ + ": exists and is not a directory");
    for (const auto& entry : fs::directory_iterator(staging_)) {
      fs::rename(entry.path(), fs::path(target_) / entry.path().filename(), ec);
      if (ec) throw InputError(target_ + ": cannot move " + entry.path().filename().string() +
                               " into place: " + ec.message());
    }
    fs::remove_all(staging_, ec);
  }
  committed_ = true;
}

}  // namespace bubbledem::render
