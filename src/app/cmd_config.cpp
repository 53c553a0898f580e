// `bubbledem config`: every key with its default, unit and allowed range.
#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "app/run_options.hpp"
#include "bubbledem/config.hpp"

namespace bubbledem::app {
namespace {

void print_defaults() {
  auto docs = config_documentation();
  size_t wk = 0, wv = 0, wu = 0, wr = 0;
  for (const auto& d : docs) {
    wk = std::max(wk, d.key.size());
    wv = std::max(wv, d.value.size());
    wu = std::max(wu, d.unit.size());
    wr = std::max(wr, d.range.size());
  }
  std::printf("%-*s  %-*s  %-*s  %-*s  %s\n", int(wk), "key", int(wv), "default", int(wu), "unit",
              int(wr), "allowed", "meaning");
  for (const auto& d : docs)
    std::printf("%-*s  %-*s  %-*s  %-*s  %s\n", int(wk), d.key.c_str(), int(wv), d.value.c_str(),
                int(wu), d.unit.c_str(), int(wr), d.range.c_str(), d.description.c_str());
}

}  // namespace

void register_config_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("config", "list the configuration keys, or check an experiment");
  auto defaults = std::make_shared<bool>(false), toml = std::make_shared<bool>(false);
  auto opts = std::make_shared<RunOptions>();
  cmd->add_flag("--defaults", *defaults, "print every key with its default, unit and range");
  cmd->add_flag("--toml", *toml,
                "print the resolved parameters (defaults, or the given experiment and --set) "
                "as an experiment file");
  opts->add_to(*cmd);
  cmd->callback([=]() {
    if (*defaults) return print_defaults();
    Params p = opts->resolve();  // throws on any bad key or value: a check of the experiment
    if (*toml) return (void)std::printf("%s", params_to_toml(p).c_str());
    std::printf("%s: all keys valid\n", opts->experiment.empty() ? "defaults" : opts->experiment.c_str());
  });
}

}  // namespace bubbledem::app
