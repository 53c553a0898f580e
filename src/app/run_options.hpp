#pragma once
// The options `simulate` (and later commands) share: an experiment file, shortcuts for the
// common keys, and --set key=value, applied in that order over the defaults.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"

namespace bubbledem::app {

struct RunOptions {
  std::string experiment;
  std::string shape;
  std::optional<double> theta_deg, x0_um;
  std::optional<int> posture;
  std::vector<std::string> settings;
  std::string out;

  void add_to(CLI::App& cmd);
  // Defaults, then the file, then the shortcuts, then --set; validated, chemistry resolved.
  Params resolve() const;
};

}  // namespace bubbledem::app
