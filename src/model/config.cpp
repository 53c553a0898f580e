#include "bubbledem/config.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bubbledem/error.hpp"
#include "model/registry.hpp"

namespace bubbledem {
namespace {

// Well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF): a --set
// value becomes a string that is printed and written to JSON, which needs UTF-8.
bool valid_utf8(const std::string& s) {
  for (size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    size_t n = b < 0x80 ? 0 : b >= 0xC2 && b <= 0xDF ? 1 : b >= 0xE0 && b <= 0xEF ? 2
             : b >= 0xF0 && b <= 0xF4 ? 3 : 4;
    if (n == 4 || i + n >= s.size()) return false;  // a bad lead byte, or cut short
    unsigned lo = b == 0xE0 ? 0xA0 : b == 0xF0 ? 0x90 : 0x80;
    unsigned hi = b == 0xED ? 0x9F : b == 0xF4 ? 0x8F : 0xBF;
    for (size_t k = 1; k <= n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if (c < (k == 1 ? lo : 0x80) || c > (k == 1 ? hi : 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

std::unique_ptr<toml::node> node_of(const SettingValue& v) {
  return std::visit([](const auto& x) -> std::unique_ptr<toml::node> {
    return std::make_unique<toml::value<std::decay_t<decltype(x)>>>(x);
  }, v);
}

std::string json_to_toml_value(const nlohmann::json& v) {
  if (v.is_string()) return "\"" + v.get<std::string>() + "\"";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  std::string out = v.dump();  // the shortest text that reads back as the same double
  if (out.find_first_of(".eE") == std::string::npos) out += ".0";
  return out;
}

}  // namespace

std::optional<SettingValue> setting_value(const toml::node& n) {
  if (auto b = n.as_boolean()) return b->get();
  if (auto i = n.as_integer()) return i->get();
  if (auto d = n.as_floating_point()) return d->get();
  if (auto s = n.as_string()) return s->get();
  return std::nullopt;
}

std::optional<std::int64_t> integer_value(const toml::node& n) {
  if (auto i = n.as_integer()) return i->get();
  return std::nullopt;
}

void set_key(Params& p, const std::string& key, const toml::node& node, const InputSource& where) {
  InputSource at{where.file, where.line, key};
  const model::Key* k = model::find_key(key);
  if (std::string why = model::removed_key(key); !k && !why.empty())
    throw InputError(at, "key '" + key + "' " + why);
  if (!k)
    throw InputError(at, "unknown key '" + key + "' (did you mean '" + model::nearest_key(key) +
                             "'? `bubbledem config --defaults` lists all keys)");
  k->read(p, node, at);
}

void set_key(Params& p, const std::string& key, const SettingValue& v, const InputSource& where) {
  set_key(p, key, *node_of(v), where);
}

toml::table parse_toml_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the " + what);
  try {
    return toml::parse(in, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) +
                     ": not valid TOML: " + std::string(e.description()));
  }
}

void apply_experiment_table(Params& p, const toml::table& t, const std::string& file,
                            const std::string& skip, const std::string& prefix) {
  for (const auto& [name, node] : t) {
    std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (prefix.empty() && key == skip) continue;
    if (const auto* sub = node.as_table())
      apply_experiment_table(p, *sub, file, skip, key);
    else
      set_key(p, key, node, {file, static_cast<int>(node.source().begin.line), key});
  }
}

void apply_experiment_file(Params& p, const std::string& path) {
  apply_experiment_table(p, parse_toml_file(path, "experiment file"), path);
}

toml::table parse_setting_value(const std::string& text) {
  try {
    return toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    return toml::table{{"v", text}};  // a bare word is a string: --set shape.name=irregular-a
  }
}

void apply_setting(Params& p, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key=value");
  std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  while (!key.empty() && key.back() == ' ') key.pop_back();
  if (!valid_utf8(assignment)) throw InputError({"--set", 0, key}, "not valid UTF-8");
  const toml::table t = parse_setting_value(text);
  set_key(p, key, *t.get("v"), {"--set", 0, key});
}

nlohmann::json params_to_json(const Params& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : model::keys()) j[k.name] = k.write(p);
  return j;
}

std::string setting_text(const Params& p, const std::string& key) {
  const model::Key* k = model::find_key(key);
  if (!k) throw std::out_of_range("setting_text: no key " + key);
  nlohmann::json v = k->write(p);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::string params_to_toml(const Params& p) {
  std::ostringstream s;
  s << "# bubbledem experiment: the fully resolved parameter set of a run.\n"
       "# `bubbledem simulate THIS_FILE --out DIR` repeats it.\n";
  for (const auto& k : model::keys()) s << k.name << " = " << json_to_toml_value(k.write(p)) << "\n";
  return s.str();
}

std::vector<KeyDoc> config_documentation() {
  Params defaults;
  std::vector<KeyDoc> out;
  for (const auto& k : model::keys())
    out.push_back({k.name, json_to_toml_value(k.write(defaults)), k.unit, k.range, k.description});
  return out;
}

}  // namespace bubbledem
