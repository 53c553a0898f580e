// Reading a swarm directory back, with every failure reported as file:line: what and why.
#include "render/swarm_data.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "bubbledem/error.hpp"
#include "bubbledem/swarm_settings.hpp"
#include "render/trajectory_rows.hpp"

namespace bubbledem::render {
namespace {

const nlohmann::json& member(const std::string& file, const std::string& where,
                             const nlohmann::json& j, const char* key, bool number) {
  if (!j.is_object() || !j.contains(key) || (number ? !j[key].is_number() : !j[key].is_string()))
    throw InputError(file + ": " + where + " has no " + (number ? "number" : "string") + " '" +
                     key + "' (written by bubbledem swarm?)");
  return j[key];
}

// One particle of swarm.json: its id, shape and diameter over the base experiment.
SwarmParticle read_particle(const std::string& file, const nlohmann::json& j, size_t i,
                            const Params& base, const std::string& dir) {
  const std::string where = "particles[" + std::to_string(i) + "]";
  SwarmParticle p;
  const nlohmann::json& id = member(file, where, j, "id", true);
  if (!id.is_number_integer()) throw InputError(file + ": " + where + ": id is not an integer");
  p.id = id.get<int>();
  if (!j.contains("parameters"))
    throw InputError(file + ": " + where + " has no 'parameters' (written by bubbledem swarm?)");
  const nlohmann::json& par = j["parameters"];
  const std::string pw = where + ".parameters";
  const double d_um = member(file, pw, par, "particle.diameter_um", true).get<double>();
  if (!(d_um > 0)) throw InputError(file + ": " + pw + ": particle.diameter_um must be > 0");
  set_parameters(p.run, base);
  p.run.dir = dir;
  p.run.shape_name = member(file, pw, par, "shape.name", false).get<std::string>();
  p.run.diameter_m = d_um * 1e-6;
  p.run.params.shape = p.run.shape_name;
  p.run.params.particle_diameter_m = p.run.diameter_m;
  for (auto [key, t] : {std::pair{"t_B_s", &p.run.t_B_s}, {"t_C_s", &p.run.t_C_s},
                        {"t_D_s", &p.run.t_D_s}, {"t_E_s", &p.run.t_E_s},
                        {"t_end_s", &p.run.t_end_s}})
    if (j.contains(key) && j[key].is_number()) *t = j[key].get<double>();
  return p;
}

std::vector<SwarmParticle> read_particles(const std::string& file, const Params& base,
                                          const std::string& dir) {
  const nlohmann::json j = read_json_file(file, "swarm.json");
  if (!j.is_object() || !j.contains("particles") || !j["particles"].is_array())
    throw InputError(file + ": no 'particles' list (is this a swarm.json written by bubbledem swarm?)");
  std::vector<SwarmParticle> out;
  std::map<int, size_t> seen;
  for (size_t i = 0; i < j["particles"].size(); ++i) {
    out.push_back(read_particle(file, j["particles"][i], i, base, dir));
    if (!seen.emplace(out.back().id, i).second)
      throw InputError(file + ": particles[" + std::to_string(i) + "]: id " +
                       std::to_string(out.back().id) + " appears twice");
  }
  if (out.empty()) throw InputError(file + ": the swarm has no particles");
  return out;
}

size_t particle_of(const CsvRow& row, const std::map<int, size_t>& index) {
  const double v = row.number("particle");
  if (!(v >= -2e9 && v <= 2e9) || v != double(int(v))) row.fail("particle", "not an integer id");
  auto it = index.find(int(v));
  if (it == index.end())
    row.fail("particle", "particle " + std::to_string(int(v)) + " is not in swarm.json");
  return it->second;
}

void read_rows(const std::string& file, std::vector<SwarmParticle>& particles) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open (missing trajectories.csv?)");
  std::string line;
  if (!std::getline(in, line)) throw InputError(file + ": empty file, expected a CSV header");
  const auto cols = header_columns(file, line, {"particle"}, "bubbledem swarm");
  std::map<int, size_t> index;
  for (size_t i = 0; i < particles.size(); ++i) index[particles[i].id] = i;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    auto cells = split_csv(line);
    check_field_count(file, n, cells.size(), cols.size());
    CsvRow row(file, n, cols, std::move(cells));
    auto& samples = particles[particle_of(row, index)].run.samples;
    samples.push_back(parse_sample(row));
    if (samples.size() > 1 && samples.back().t_s < samples[samples.size() - 2].t_s)
      row.fail("t_s", "times go backwards for this particle");
  }
}

}  // namespace

bool is_swarm_dir(const std::string& dir) {
  return std::filesystem::exists(dir + "/swarm.json") &&
         !std::filesystem::exists(dir + "/summary.json");
}

SwarmData load_swarm(const std::string& dir) {
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir + ": no such swarm directory (make one with bubbledem swarm --out)");
  SwarmData s;
  s.dir = dir;
  s.base = load_swarm_experiment(dir + "/experiment.toml", {}).base;
  s.particles = read_particles(dir + "/swarm.json", s.base, dir);
  const std::string csv = dir + "/trajectories.csv";
  read_rows(csv, s.particles);
  for (const auto& p : s.particles) {
    const std::string what = "particle " + std::to_string(p.id);
    if (p.run.samples.empty())
      throw InputError(csv + ": " + what + " of swarm.json has no rows: the file is cut short (an "
                       "interrupted copy?); rerun bubbledem swarm");
    check_ends_at(csv, what, p.run.t_last(), p.run.t_end_s, "swarm.json", "bubbledem swarm");
  }
  s.t_first_s = s.particles.front().run.t_first();
  s.t_last_s = s.particles.front().run.t_last();
  for (const auto& p : s.particles) {
    s.t_first_s = std::min(s.t_first_s, p.run.t_first());
    s.t_last_s = std::max(s.t_last_s, p.run.t_last());
  }
  return s;
}

std::vector<size_t> present_at(const SwarmData& swarm, double t) {
  std::vector<size_t> out;
  for (size_t i = 0; i < swarm.particles.size(); ++i)
    if (swarm.particles[i].run.t_first() <= t && t <= swarm.particles[i].run.t_last())
      out.push_back(i);
  return out;
}

}  // namespace bubbledem::render
