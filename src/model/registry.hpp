#pragma once
// The table of configuration keys. Each entry knows how to read its value from a TOML node
// into Params (with unit conversion and range check), how to check the value Params holds
// against the same range (validate, for Params filled by hand), and how to write it back out.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "bubbledem/error.hpp"
#include "bubbledem/params.hpp"

namespace bubbledem::model {

struct Key {
  std::string name, unit, range, description;
  std::function<void(Params&, const toml::node&, const InputSource& where)> read;
  std::function<nlohmann::json(const Params&)> write;  // in the key's unit
  // The typed value's check: the range `read` applies, on the SI value in Params (the message
  // gives the value in the key's unit). Throws InputError at `where`.
  std::function<void(const Params&, const InputSource& where)> check;
};

const std::vector<Key>& keys();
// The keys of the flow and of the efficiency search (registry_flow.cpp), appended to `v`.
void add_flow_keys(std::vector<Key>& v);
const Key* find_key(const std::string& name);
std::string nearest_key(const std::string& name);
// For a key that existed once and was removed: why, and what replaces it ("" otherwise).
std::string removed_key(const std::string& name);

}  // namespace bubbledem::model
