#include "bubbledem/error.hpp"

namespace bubbledem {
namespace {

std::string located(const InputSource& s, const std::string& message) {
  std::string place = s.file;
  if (s.line > 0) place += ":" + std::to_string(s.line);
  if (s.key.empty()) return place.empty() ? message : place + ": " + message;
  // A command-line option names its key with a space ("--set key"), a file with a colon.
  std::string sep = s.line == 0 && s.file.rfind("--", 0) == 0 ? " " : ": ";
  return (place.empty() ? s.key : place + sep + s.key) + ": " + message;
}

}  // namespace

InputError::InputError(InputSource source, const std::string& message)
    : std::runtime_error(located(source, message)), source_(std::move(source)), message_(message) {}

}  // namespace bubbledem
