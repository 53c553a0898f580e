#include "bubbledem/io/run_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <numbers>

#include "bubbledem/config.hpp"
#include "bubbledem/base/files.hpp"
#include "io/csv_rows.hpp"

namespace bubbledem::io {
namespace {

constexpr double kRadToDeg = 180 / std::numbers::pi;

std::string event_label(const TrajectoryResult& r, double t) {
  std::string out = t == 0 ? "A" : "";
  for (const EventInfo& e : kEvents)
    if (const auto& s = r.events.*e.sample; s && s->t_s == t)
      out += (out.empty() ? "" : "+") + std::string(e.name);
  return out;
}

nlohmann::json opt(const std::optional<double>& v, double scale = 1) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

nlohmann::json event_time(const std::optional<Sample>& s) {
  return s ? nlohmann::json(s->t_s) : nlohmann::json(nullptr);
}

nlohmann::json event_speed(const std::optional<Sample>& s) {
  return s ? nlohmann::json(s->speed() * 1e3) : nlohmann::json(nullptr);
}

}  // namespace

std::vector<TrajectoryColumn> trajectory_columns(const TrajectoryResult& r) {
  using Kind = TrajectoryColumn::Kind;
  std::vector<TrajectoryColumn> c;
  for (const char* name : {"t_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "speed_mm_s",
                           "wx_rad_s", "wy_rad_s", "wz_rad_s", "qw", "qx", "qy", "qz", "h_m",
                           "alpha_deg"})
    c.push_back({name, Kind::real, {}, {}});
  c.push_back({"stage", Kind::integer, {}, {}});
  c.push_back({"attached", Kind::boolean, {}, {}});
  c.push_back({"event", Kind::text, {}, {}});
  const Params& p = r.params;
  for (const ForceInfo& f : kForces)
    if (p.on(f.force)) c.push_back({force_column(f.force), Kind::real, {}, {}});
  for (auto& col : c) {
    if (col.kind == Kind::text) col.labels.reserve(r.samples.size());
    else col.values.reserve(r.samples.size());
  }
  for (const auto& s : r.samples) {
    size_t k = 0;
    for (double v : {s.t_s, s.x.x(), s.x.y(), s.x.z(), s.v.x(), s.v.y(), s.v.z(), s.speed() * 1e3,
                     s.omega.x(), s.omega.y(), s.omega.z(), s.q.w(), s.q.x(), s.q.y(), s.q.z(),
                     s.h_m, s.alpha_rad * kRadToDeg, double(s.stage), s.attached ? 1.0 : 0.0})
      c[k++].values.push_back(v);
    c[k++].labels.push_back(event_label(r, s.t_s));
    for (const ForceInfo& f : kForces)
      if (p.on(f.force)) c[k++].values.push_back(s.normal_N[static_cast<int>(f.force)]);
  }
  return c;
}

std::string trajectory_csv(const TrajectoryResult& r) {
  const std::vector<TrajectoryColumn> columns = trajectory_columns(r);
  std::string out = csv_header(columns) + "\n";
  for (size_t row = 0; row < r.samples.size(); ++row) out += csv_row(columns, row) + "\n";
  return out;
}

nlohmann::json trajectory_summary(const TrajectoryResult& r) {
  const Events& e = r.events;
  nlohmann::json j;
  j["shape"] = r.shape_name;
  j["captured"] = r.captured;
  j["end_reason"] = end_reason_name(r.end_reason);
  if (!r.error.empty()) j["error"] = r.error;
  j["collision_angle_deg"] = opt(r.collision_angle_deg());
  j["speed_at_collision_mm_s"] = event_speed(e.C);
  j["terminal_velocity_mm_s"] = r.terminal_velocity_m_s * 1e3;
  j["max_speed_mm_s"] = r.max_speed_m_s * 1e3;
  j["induction_time_ms"] = opt(r.induction_time_s(), 1e3);
  for (const EventInfo& ev : kEvents)
    j[std::string("t_") + ev.name + "_s"] = event_time(e.*ev.sample);
  j["speed_at_B_mm_s"] = event_speed(e.B);
  j["speed_at_D_mm_s"] = event_speed(e.D);
  j["speed_at_E_mm_s"] = event_speed(e.E);
  j["steps"] = r.steps;
  j["wall_time_s"] = r.wall_time_s;
  j["parameters"] = params_to_json(r.params);
  return j;
}

void write_run(const TrajectoryResult& r, const std::string& dir) {
  ensure_directory(dir);
  write_file_atomic(dir + "/trajectory.csv", trajectory_csv(r));
  write_file_atomic(dir + "/experiment.toml", params_to_toml(r.params));
  write_file_atomic(dir + "/summary.json", trajectory_summary(r).dump(2) + "\n");
}

}  // namespace bubbledem::io
