// The [swarm] table of an experiment file (swarm_settings.hpp, docs/swarm.md).
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <map>

#include "bubbledem/config.hpp"
#include "bubbledem/swarm_settings.hpp"

namespace bubbledem {
namespace {

constexpr int kMaxParticles = 100000;

[[noreturn]] void bad(const InputSource& at, const std::string& msg) { throw InputError(at, msg); }

double number(const toml::node& v, const InputSource& at, double lo, double hi,
              const std::string& range) {
  std::optional<double> x = v.value<double>();
  if (!x || !std::isfinite(*x) || *x < lo || *x > hi)
    bad(at, "expected a number in " + range);
  return *x;
}
double positive(const toml::node& v, const InputSource& at) {
  return number(v, at, std::nextafter(0.0, 1.0), 1e300, "(0, inf)");
}

const toml::array& list(const toml::node& v, const InputSource& at, size_t max_size) {
  const toml::array* a = v.as_array();
  if (!a || a->empty()) bad(at, "expected a non-empty list");
  if (a->size() > max_size) bad(at, fmt::format("a list of at most {} values", max_size));
  return *a;
}

std::vector<double> positive_list_um(const toml::node& v, const InputSource& at) {
  std::vector<double> out;
  for (const auto& x : list(v, at, kMaxParticles)) out.push_back(positive(x, at) * 1e-6);
  return out;
}

// A list of [x, y, z] in `unit`, times `scale` to SI.
std::vector<Eigen::Vector3d> vectors(const toml::node& v, const InputSource& at,
                                     const std::string& unit, double scale) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& row : list(v, at, kMaxParticles)) {
    const toml::array* xyz = row.as_array();
    if (!xyz || xyz->size() != 3)
      bad(at, fmt::format("entry {}: expected [x, y, z] in {}", out.size(), unit));
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k) p(k) = number(*xyz->get(k), at, -1e9, 1e9, "[-1e9, 1e9] " + unit);
    out.push_back(p * scale);
  }
  return out;
}

using Setter = std::function<void(SwarmSettings&, const toml::node&, const InputSource&)>;

// The particles: how many, where, of what.
std::map<std::string, Setter> particle_setters() {
  return {
      {"count", [](auto& s, auto& v, auto& at) {
         s.count = static_cast<int>(number(v, at, 1, kMaxParticles, fmt::format("[1, {}]", kMaxParticles)));
         if (!v.is_integer()) bad(at, "expected a whole number of particles");
       }},
      {"seed", [](auto& s, auto& v, auto& at) {
         if (!v.is_integer() || *v.template value<std::int64_t>() < 0) bad(at, "expected a whole number >= 0");
         s.seed = static_cast<std::uint64_t>(*v.template value<std::int64_t>());
       }},
      {"positions_um", [](auto& s, auto& v, auto& at) { s.positions_m = vectors(v, at, "um", 1e-6); }},
      {"velocities_mm_s", [](auto& s, auto& v, auto& at) { s.velocities_m_s = vectors(v, at, "mm/s", 1e-3); }},
      {"release", [](auto& s, auto& v, auto& at) {
         s.release = v.template value<std::string>().value_or("");
         if (s.release != "cloud" && s.release != "shell") bad(at, "expected \"cloud\" or \"shell\"");
       }},
      {"shell_distance_um", [](auto& s, auto& v, auto& at) { s.shell_distance_m = positive(v, at) * 1e-6; }},
      {"velocity_sd_mm_s", [](auto& s, auto& v, auto& at) { s.velocity_sd_m_s = number(v, at, 0, 1e4, "[0, 1e4]") * 1e-3; }},
      {"cloud_radius_um", [](auto& s, auto& v, auto& at) { s.cloud_radius_m = positive(v, at) * 1e-6; }},
      {"cloud_height_um", [](auto& s, auto& v, auto& at) { s.cloud_height_m = positive(v, at) * 1e-6; }},
      {"shapes", [](auto& s, auto& v, auto& at) {
         s.shapes.clear();
         for (const auto& x : list(v, at, kMaxParticles)) {
           if (!x.is_string() || x.template value<std::string>()->empty()) bad(at, "expected shape names");
           s.shapes.push_back(*x.template value<std::string>());
         }
       }},
      {"diameters_um", [](auto& s, auto& v, auto& at) { s.diameters_m = positive_list_um(v, at); }},
      {"densities_kg_m3", [](auto& s, auto& v, auto& at) {
         s.densities_kg_m3 = positive_list_um(v, at);
         for (double& d : s.densities_kg_m3) d *= 1e6;
       }},
      {"diameter_range_um", [](auto& s, auto& v, auto& at) {
         std::vector<double> r = positive_list_um(v, at);
         if (r.size() != 2) bad(at, "expected [min, max] in um");
         s.diameter_min_m = r[0];
         s.diameter_max_m = r[1];
       }},
      {"sample_interval_s", [](auto& s, auto& v, auto& at) { s.sample_interval_s = positive(v, at); }},
  };
}

// How they act on each other (PairSettings).
std::map<std::string, Setter> pair_setters() {
  return {
      {"contact_model", [](auto& s, auto& v, auto& at) {
         std::string m = v.template value<std::string>().value_or("");
         if (m != "linear" && m != "hertz") bad(at, "expected \"linear\" or \"hertz\"");
         s.pair.contact = m == "linear" ? PairContactModel::linear : PairContactModel::hertz;
       }},
      {"stiffness_N_m", [](auto& s, auto& v, auto& at) { s.pair.stiffness_N_m = positive(v, at); }},
      {"youngs_modulus_Pa", [](auto& s, auto& v, auto& at) { s.pair.youngs_modulus_Pa = positive(v, at); }},
      {"poisson_ratio", [](auto& s, auto& v, auto& at) { s.pair.poisson_ratio = number(v, at, 0, 0.4999, "[0, 0.5)"); }},
      {"restitution", [](auto& s, auto& v, auto& at) {
         s.pair.restitution = number(v, at, 1e-6, 1, "[1e-6, 1]");
       }},
      {"friction_coefficient", [](auto& s, auto& v, auto& at) { s.pair.friction_coefficient = number(v, at, 0, 10, "[0, 10]"); }},
      {"tangential_spring", [](auto& s, auto& v, auto& at) {
         if (!v.is_boolean()) bad(at, "expected true or false");
         s.pair.tangential_spring = *v.template value<bool>();
       }},
      {"tangential_stiffness_ratio", [](auto& s, auto& v, auto& at) { s.pair.tangential_stiffness_ratio = number(v, at, 1e-3, 10, "[1e-3, 10]"); }},
      {"steps_per_contact", [](auto& s, auto& v, auto& at) { s.pair.steps_per_contact = number(v, at, 4, 1e6, "[4, 1e6]"); }},
      {"lubrication", [](auto& s, auto& v, auto& at) {
         if (!v.is_boolean()) bad(at, "expected true or false");
         s.pair.lubrication = *v.template value<bool>();
       }},
      {"lubrication_range_diameters", [](auto& s, auto& v, auto& at) { s.pair.lubrication_range_diameters = number(v, at, 0, 10, "[0, 10]"); }},
      {"lubrication_min_gap_nm", [](auto& s, auto& v, auto& at) { s.pair.lubrication_min_gap_m = positive(v, at) * 1e-9; }},
  };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = [] {
    auto all = particle_setters();
    all.merge(pair_setters());
    return all;
  }();
  return table;
}

std::string allowed_keys() {
  std::string out;
  for (const auto& [k, f] : setters()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

void apply_assignment(SwarmExperiment& x, const std::string& assignment) {
  const std::string prefix = "swarm.";
  if (assignment.rfind(prefix, 0) != 0) return apply_setting(x.base, assignment);
  auto eq = assignment.find('=');
  if (eq == std::string::npos) throw InputError("--set '" + assignment + "': expected key=value");
  std::string key = assignment.substr(prefix.size(), eq - prefix.size());
  while (!key.empty() && key.back() == ' ') key.pop_back();
  const toml::table t = parse_setting_value(assignment.substr(eq + 1));
  set_swarm_key(x.swarm, key, *t.get("v"), {"--set", 0, "swarm." + key});
}

void apply_typed_setting(SwarmExperiment& x, const std::string& key, const toml::node& value) {
  const std::string prefix = "swarm.";
  if (key.rfind(prefix, 0) != 0) return set_key(x.base, key, value, {"--set", 0, key});
  set_swarm_key(x.swarm, key.substr(prefix.size()), value, {"--set", 0, key});
}

}  // namespace

void set_swarm_key(SwarmSettings& s, const std::string& key, const toml::node& value,
                   const InputSource& where) {
  auto it = setters().find(key);
  if (it == setters().end())
    bad(where, "unknown key 'swarm." + key + "' (allowed in [swarm]: " + allowed_keys() + ")");
  it->second(s, value, where);
}

void validate_swarm(const SwarmSettings& s, const std::string& where) {
  if (s.count <= 0) throw InputError(where + ": [swarm] needs count = N (N >= 1 particles)");
  if (!s.positions_m.empty() && static_cast<int>(s.positions_m.size()) != s.count)
    throw InputError(fmt::format("{}: swarm.positions_um has {} positions for count = {}", where,
                                 s.positions_m.size(), s.count));
  if (!s.velocities_m_s.empty() && static_cast<int>(s.velocities_m_s.size()) != s.count)
    throw InputError(fmt::format("{}: swarm.velocities_mm_s has {} velocities for count = {}", where,
                                 s.velocities_m_s.size(), s.count));
  if (s.diameter_max_m < s.diameter_min_m)
    throw InputError(where + ": swarm.diameter_range_um: min exceeds max");
  if (s.diameter_max_m > 0 && !s.diameters_m.empty())
    throw InputError(where + ": swarm.diameters_um and swarm.diameter_range_um exclude each other");
}

SwarmExperiment load_swarm_experiment(const std::string& path,
                                      const std::vector<std::string>& assignments,
                                      const TypedSettings& settings) {
  SwarmExperiment x;
  const toml::table t = parse_toml_file(path, "experiment file");
  apply_experiment_table(x.base, t, path, "swarm");
  const toml::table* sw = t["swarm"].as_table();
  if (!sw) throw InputError(path + ": a swarm experiment needs a [swarm] table (count = N, ...)");
  for (const auto& [k, v] : *sw)
    set_swarm_key(x.swarm, std::string(k.str()), v,
                  {path, static_cast<int>(v.source().begin.line), "swarm." + std::string(k.str())});
  for (const auto& a : assignments) apply_assignment(x, a);
  for (const auto& [key, value] : settings) apply_typed_setting(x, key, *value);
  validate_swarm(x.swarm, path);
  validate(x.base);
  resolve_chemistry(x.base);
  return x;
}

}  // namespace bubbledem
