#pragma once
#include <stdexcept>
#include <string>

namespace bubbledem {

// Where a bad input came from: a file and line (line 0: the file as a whole), or a command-line
// option ("--set", "--theta-deg", ...), and the key it set ("" when none).
struct InputSource {
  std::string file;
  int line = 0;
  std::string key;
};

// A problem with what the user gave us (file, key, value): reported as one clear message
// and a non-zero exit, never as a crash. With a source, what() reads "file:line: key: message"
// (a command-line option: "--set key: message"), and the parts stay available as fields.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what), message_(what) {}
  InputError(InputSource source, const std::string& message);
  const std::string& file() const { return source_.file; }
  int line() const { return source_.line; }
  const std::string& key() const { return source_.key; }
  const std::string& message() const { return message_; }  // without the source

 private:
  InputSource source_;
  std::string message_;
};

// The simulation reached a state it cannot continue from (non-finite numbers, ...).
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace bubbledem
