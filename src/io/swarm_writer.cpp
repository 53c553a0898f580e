#include "bubbledem/io/swarm_writer.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "bubbledem/base/files.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/io/run_writer.hpp"
#include "bubbledem/physics/pair_contact.hpp"
#include "io/csv_rows.hpp"

namespace bubbledem::io {
namespace {

nlohmann::json scaled(const std::vector<double>& v, double k) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(in_unit(x, 1 / k));
  return out;
}

nlohmann::json pair_json(const PairSettings& p) {
  return {{"contact_model", pair_contact_model_name(p.contact)},
          {"stiffness_N_m", p.stiffness_N_m},
          {"youngs_modulus_Pa", p.youngs_modulus_Pa},
          {"poisson_ratio", p.poisson_ratio},
          {"restitution", p.restitution},
          {"friction_coefficient", p.friction_coefficient},
          {"tangential_spring", p.tangential_spring},
          {"tangential_stiffness_ratio", p.tangential_stiffness_ratio},
          {"steps_per_contact", p.steps_per_contact},
          {"lubrication", p.lubrication},
          {"lubrication_range_diameters", p.lubrication_range_diameters},
          {"lubrication_min_gap_nm", in_unit(p.lubrication_min_gap_m, 1e-9)}};
}

// The series as columns (the formatter of trajectory.csv writes them).
std::vector<TrajectoryColumn> series_columns(const std::vector<SwarmSeriesRow>& rows) {
  using Kind = TrajectoryColumn::Kind;
  std::vector<TrajectoryColumn> c;
  for (const auto& [name, kind] : {std::pair{"t_s", Kind::real},
                                   {"captured", Kind::integer},
                                   {"captured_fraction", Kind::real},
                                   {"coverage_fraction", Kind::real},
                                   {"detachments", Kind::integer},
                                   {"active", Kind::integer},
                                   {"pairs_in_range", Kind::integer},
                                   {"contacts", Kind::integer}})
    c.push_back({name, kind, {}, {}});
  for (const auto& s : rows) {
    size_t k = 0;
    for (double v :
         {s.t_s, double(s.captured), s.captured_fraction, s.coverage_fraction,
          double(s.detachments), double(s.active), double(s.pairs_in_range), double(s.contacts)})
      c[k++].values.push_back(v);
  }
  return c;
}

nlohmann::json series_json(const std::vector<SwarmSeriesRow>& rows) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& col : series_columns(rows)) {
    nlohmann::json values = nlohmann::json::array();
    for (double v : col.values)
      values.push_back(col.kind == TrajectoryColumn::Kind::real ? nlohmann::json(v)
                                                                : nlohmann::json(long(v)));
    j[col.name] = values;
  }
  return j;
}

nlohmann::json cost_json(const SwarmResult& r) {
  return {{"steps", r.steps},
          {"particle_steps", r.particle_steps},
          {"pair_checks", r.pair_checks},
          {"wall_time_s", r.wall_time_s},
          {"wall_time_per_particle_step_s",
           r.particle_steps > 0 ? nlohmann::json(r.wall_time_s / double(r.particle_steps))
                                : nlohmann::json(nullptr)},
          {"max_overlap_fraction", r.max_overlap_fraction}};
}

// A JSON value as TOML text (strings with JSON's escapes, which TOML's basic strings share).
std::string toml_value(const nlohmann::json& v) {
  if (v.is_array()) {
    std::string out = "[";
    for (const auto& x : v) out += (out.size() > 1 ? ", " : "") + toml_value(x);
    return out + "]";
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (std::isnan(d)) return "nan";
    if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
    std::string out = v.dump();  // the shortest text that reads back as the same double
    if (out.find_first_of(".eE") == std::string::npos) out += ".0";
    return out;
  }
  return v.dump();  // integers, strings
}

}  // namespace

nlohmann::json swarm_settings_json(const SwarmSettings& s) {
  nlohmann::json j;
  j["count"] = s.count;
  j["seed"] = s.seed;
  nlohmann::json positions = nlohmann::json::array();
  for (const auto& x : s.positions_m) positions.push_back({in_unit(x.x(), 1e-6), in_unit(x.y(), 1e-6), in_unit(x.z(), 1e-6)});
  j["positions_um"] = s.positions_m.empty() ? nlohmann::json(nullptr) : positions;
  nlohmann::json velocities = nlohmann::json::array();
  for (const auto& v : s.velocities_m_s) velocities.push_back({in_unit(v.x(), 1e-3), in_unit(v.y(), 1e-3), in_unit(v.z(), 1e-3)});
  j["velocities_mm_s"] = s.velocities_m_s.empty() ? nlohmann::json(nullptr) : velocities;
  j["release"] = s.release;
  auto or_default = [](double v, double scale) {  // 0: the default (the bubble radius), null
    return v > 0 ? nlohmann::json(in_unit(v, 1 / scale)) : nlohmann::json(nullptr);
  };
  j["cloud_radius_um"] = or_default(s.cloud_radius_m, 1e6);
  j["cloud_height_um"] = or_default(s.cloud_height_m, 1e6);
  j["shell_distance_um"] = or_default(s.shell_distance_m, 1e6);
  j["velocity_sd_mm_s"] = in_unit(s.velocity_sd_m_s, 1e-3);
  j["shapes"] = s.shapes;
  j["diameters_um"] = scaled(s.diameters_m, 1e6);
  j["densities_kg_m3"] = scaled(s.densities_kg_m3, 1);
  const bool range = s.diameter_min_m != 0 || s.diameter_max_m != 0;
  j["diameter_range_um"] = range ? nlohmann::json({in_unit(s.diameter_min_m, 1e-6), in_unit(s.diameter_max_m, 1e-6)})
                                 : nlohmann::json(nullptr);
  j["pair"] = pair_json(s.pair);
  j["sample_interval_s"] = s.sample_interval_s;
  return j;
}

std::string swarm_settings_toml(const SwarmSettings& s) {
  if (s.seed > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
    throw std::logic_error("swarm seed " + std::to_string(s.seed) +
                           " does not fit a TOML integer (at most 2^63 - 1)");
  const nlohmann::json j = swarm_settings_json(s);
  std::string out = "\n[swarm]\n";
  auto line = [&out](const std::string& key, const nlohmann::json& v) {
    if (v.is_null() || (v.is_array() && v.empty())) return;  // not given: the default
    out += key + " = " + toml_value(v) + "\n";
  };
  for (const char* key :
       {"count", "seed", "positions_um", "velocities_mm_s", "release", "cloud_radius_um",
        "cloud_height_um", "shell_distance_um", "velocity_sd_mm_s", "shapes",
        "diameters_um", "densities_kg_m3", "diameter_range_um", "sample_interval_s"})
    line(key, j[key]);
  for (const char* key : {"contact_model", "stiffness_N_m", "youngs_modulus_Pa", "poisson_ratio",
                          "restitution", "friction_coefficient", "tangential_spring",
                          "tangential_stiffness_ratio", "steps_per_contact", "lubrication",
                          "lubrication_range_diameters", "lubrication_min_gap_nm"})
    line(key, j["pair"][key]);
  return out;
}

std::vector<TrajectoryColumn> swarm_series_columns(const SwarmResult& r) {
  return series_columns(r.series);
}

nlohmann::json swarm_summary(const SwarmResult& r) {
  nlohmann::json j;
  nlohmann::json particles = nlohmann::json::array();
  int detachments = 0;
  for (const auto& p : r.particles) {
    nlohmann::json s = trajectory_summary(p.result);
    s["id"] = p.id;
    s["detachments"] = p.detachments;
    s["residual_force_N"] = p.residual_force_N;
    particles.push_back(std::move(s));
    detachments += p.detachments;
  }
  j["particles"] = std::move(particles);
  j["count"] = r.particles.size();
  j["captured"] = r.captured();
  j["captured_fraction"] = r.series.empty() ? 0.0 : r.series.back().captured_fraction;
  j["coverage_fraction"] = r.coverage_fraction();
  j["detachments"] = detachments;
  j["series"] = series_json(r.series);
  j["cost"] = cost_json(r);
  j["parameters"] = params_to_json(r.base);
  j["swarm"] = swarm_settings_json(r.settings);
  return j;
}

std::string swarm_trajectories_csv(const SwarmResult& r) {
  std::string header, body;
  for (const auto& p : r.particles) {
    const std::vector<TrajectoryColumn> columns = trajectory_columns(p.result);
    const std::string h = csv_header(columns);
    if (header.empty()) header = h;
    if (h != header)
      throw std::logic_error("trajectories.csv: particle " + std::to_string(p.id) +
                             " has the columns " + h + ", particle " +
                             std::to_string(r.particles.front().id) + " has " + header);
    const std::string id = std::to_string(p.id) + ",";
    for (size_t row = 0; row < p.result.samples.size(); ++row)
      body += id + csv_row(columns, row) + "\n";
  }
  if (header.empty()) {  // no particles: the columns the base experiment gives
    TrajectoryResult none;
    none.params = r.base;
    header = csv_header(trajectory_columns(none));
  }
  return "particle," + header + "\n" + body;
}

std::string swarm_series_csv(const SwarmResult& r) {
  const std::vector<TrajectoryColumn> columns = series_columns(r.series);
  std::string out = csv_header(columns) + "\n";
  for (size_t row = 0; row < r.series.size(); ++row) out += csv_row(columns, row) + "\n";
  return out;
}

void write_swarm(const SwarmResult& r, const std::string& dir) {
  const std::pair<const char*, std::string> files[] = {
      {"trajectories.csv", swarm_trajectories_csv(r)},
      {"series.csv", swarm_series_csv(r)},
      {"experiment.toml", params_to_toml(r.base) + swarm_settings_toml(r.settings)},
      {"swarm.json", swarm_summary(r).dump(2) + "\n"}};
  ensure_directory(dir);
  for (const auto& [name, content] : files) write_file_atomic(dir + "/" + name, content);
}

}  // namespace bubbledem::io
