#pragma once
// Experiment files (TOML) and --set overrides: every key has a unit in its name, a default,
// an allowed range and a description; unknown keys are rejected with the nearest valid one.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"

namespace bubbledem {

struct KeyDoc {
  std::string key, value, unit, range, description;
};

// Every key with its default value, unit, allowed range and meaning, in a stable order.
std::vector<KeyDoc> config_documentation();

// Reads an experiment file over the defaults. Throws InputError naming file, key and value.
void apply_experiment_file(Params& p, const std::string& path);
// Applies "key=value" (value in TOML syntax; bare words are strings).
void apply_setting(Params& p, const std::string& assignment);
// Cross-key checks that no single key can make (run after all settings are applied).
void validate(const Params& p);

// The resolved parameter set: a JSON object keyed by the config keys, and the same as an
// experiment file that repeats the run.
nlohmann::json params_to_json(const Params& p);
std::string params_to_toml(const Params& p);

}  // namespace bubbledem
