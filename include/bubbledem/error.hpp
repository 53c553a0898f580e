#pragma once
#include <stdexcept>
#include <string>

namespace bubbledem {

// A problem with what the user gave us (file, key, value): reported as one clear message
// and a non-zero exit, never as a crash.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// The simulation reached a state it cannot continue from (non-finite numbers, ...).
class SimulationError : public std::runtime_error {
 public:
  explicit SimulationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace bubbledem
