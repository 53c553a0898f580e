#pragma once
// Experiment files (TOML) and --set overrides: every key has a unit in its name, a default,
// an allowed range and a description; unknown keys are rejected with the nearest valid one.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <toml++/toml.h>
#include <utility>
#include <variant>
#include <vector>

#include "bubbledem/error.hpp"
#include "bubbledem/params.hpp"

namespace bubbledem {

// SI back to a key's unit, rounded to 14 significant digits so that 500e-6 m reads 500 um
// rather than 500.00000000000006 (far below any physical tolerance), and a file written with
// it reads back as the value it was given.
inline double in_unit(double si, double scale) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.14g", si / scale);
  return std::strtod(buf, nullptr);
}

struct KeyDoc {
  std::string key, value, unit, range, description;
};

// Every key with its default value, unit, allowed range and meaning, in a stable order.
std::vector<KeyDoc> config_documentation();

// A typed value for a key: what a TOML scalar or a command-line option holds.
using SettingValue = std::variant<bool, std::int64_t, double, std::string>;
// A TOML scalar's value; empty for arrays, tables and dates.
std::optional<SettingValue> setting_value(const toml::node& n);
// A TOML integer's value; empty for anything else, a float included (toml++'s value<int64_t>()
// converts a float out of int64's range with undefined behaviour: found by the study fuzzer).
std::optional<std::int64_t> integer_value(const toml::node& n);

// Sets one key from a typed value or a TOML node (converted to the key's unit and checked
// against its range). Throws InputError with `where` (file and line, or the option) and the
// key, for an unknown key, a value of the wrong type or out of range.
void set_key(Params& p, const std::string& key, const SettingValue& v, const InputSource& where);
void set_key(Params& p, const std::string& key, const toml::node& v, const InputSource& where);

// Reads an experiment file over the defaults. Throws InputError naming file, key and value.
void apply_experiment_file(Params& p, const std::string& path);
// A TOML file (`what` names it in errors: "experiment file"); throws InputError with the line.
toml::table parse_toml_file(const std::string& path, const std::string& what);
// Every key of t over p (nested tables as dotted keys: [particle] diameter_um = 1 is
// particle.diameter_um), errors naming `file` and the line; the top-level table `skip` (a
// [swarm] table, say) is left out.
void apply_experiment_table(Params& p, const toml::table& t, const std::string& file,
                            const std::string& skip = "", const std::string& prefix = "");
// A --set value as TOML ("v = TEXT"); a bare word that is not TOML is a string.
toml::table parse_setting_value(const std::string& text);
// Applies "key=value" from --set (value in TOML syntax; bare words are strings).
void apply_setting(Params& p, const std::string& assignment);

// What a command line or a script gives for one run, applied over the defaults in this
// order: the experiment file, the shortcuts (shape, theta_deg, x0_um, posture), the
// "key=value" assignments (--set), then the typed settings. A shortcut or typed setting that
// is refused names itself as the command line's option would ("--theta-deg", "--set key").
// Typed values (Python's settings): config keys with a TOML scalar or array each, as a file
// would hold it.
using TypedSettings = std::vector<std::pair<std::string, std::shared_ptr<const toml::node>>>;

struct RunInputs {
  std::string experiment;  // "": none
  std::string shape;       // "": keep shape.name
  std::optional<double> theta_deg, x0_um;
  std::optional<std::int64_t> posture;
  std::vector<std::string> assignments;  // "key=value", TOML syntax
  TypedSettings settings;                // applied after the assignments
};
// Resolves, validates and fills the chemistry (resolve_chemistry). theta_deg at a row of
// Table 2 (35.6, 55.4, 85.7) takes that row's chemistry, dropping an earlier one. Throws
// InputError.
Params resolve_run_inputs(const RunInputs& in);

// The resolved parameter set: a JSON object keyed by the config keys, and the same as an
// experiment file that repeats the run.
nlohmann::json params_to_json(const Params& p);
// One key's value as the experiment file spells it, strings unquoted ("surface" for film.model);
// throws std::out_of_range for an unknown key.
std::string setting_text(const Params& p, const std::string& key);
std::string params_to_toml(const Params& p);

}  // namespace bubbledem
