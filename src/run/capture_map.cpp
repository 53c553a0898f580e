// The capture map over the release plane (capture_map.hpp).
#include "bubbledem/run/capture_map.hpp"

#include <fmt/format.h>

#include <mutex>
#include <numbers>

#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/base/task_pool.hpp"
#include "bubbledem/run/critical.hpp"
#include "run/line_scan.hpp"
#include "run/outcome_grid.hpp"

namespace bubbledem {
namespace {

struct RayResult {
  MapRay ray;
  bool reached_at_axis = false;
  int trajectories = 0;
  long steps = 0;
};

RayResult scan_ray(const Model& m, double azimuth_rad) {
  const Params& p = m.params;
  OutcomeGrid g(m, azimuth_rad, StopAt::stable_tpcl);
  LineScan s = scan_line(g, scan_cells(p));
  RayResult out;
  out.ray.azimuth_rad = azimuth_rad;
  for (const auto& [k, run] : g.runs())
    out.ray.points.push_back({g.x(k), run.captured, run.end_reason, run.angle_deg, run.induction_time_s});
  for (const auto& t : s.transitions)
    out.ray.transitions.push_back({g.x(t.captured_k()), g.x(t.lo), g.x(t.hi), t.capture_ends});
  out.ray.area_fraction = captured_area_fraction(s, g.grid_m(), p.bubble_radius_m);
  if (auto k = outermost_captured(s)) out.ray.outermost_captured_m = g.x(*k);
  out.reached_at_axis = g.run(0).reached;
  out.trajectories = g.trajectories();
  out.steps = g.steps();
  return out;
}

void check(const Params& p, const CaptureMapOptions& o) {
  if (p.critical_scan_step_m == 0)
    throw InputError("capture map: critical.scan_step_um = 0: the map scans every ray, give a "
                     "step > 0 um");
  if (o.azimuths < 1) throw InputError(fmt::format("capture map: {} azimuths: need at least 1", o.azimuths));
  if (p.x0_m != 0 || p.y0_m != 0)
    throw InputError("capture map: release.x0_um and release.y0_um must be 0: the map sets the "
                     "release point itself");
}

}  // namespace

CaptureMap compute_capture_map(const Params& p, const Shape& shape, const CaptureMapOptions& o) {
  check(p, o);
  const Model model = compile(p, shape);  // one for every ray and thread
  std::vector<RayResult> rays(o.azimuths);
  std::vector<Task> tasks;
  std::mutex mutex;
  int done = 0;
  for (int i = 0; i < o.azimuths; ++i)
    tasks.push_back({std::nullopt, false, [&, i] {
                       rays[i] = scan_ray(model, 2 * std::numbers::pi * i / o.azimuths);
                       std::lock_guard<std::mutex> lock(mutex);
                       if (o.ray_done) o.ray_done(++done, o.azimuths);
                     }});
  run_tasks(tasks, o.jobs);
  if (!rays[0].reached_at_axis)
    throw InputError("capture map: the release on the bubble's axis never reached the bubble "
                     "(run.max_time_s too short?)");
  CaptureMap m;
  m.bubble_radius_m = p.bubble_radius_m;
  m.tolerance_m = p.critical_tolerance_m;
  m.scan_step_m = static_cast<double>(scan_cells(p)) * p.critical_tolerance_m;
  m.extent_m = rays[0].ray.points.back().offset_m;
  for (auto& r : rays) {
    m.area_fraction += r.ray.area_fraction / o.azimuths;
    m.trajectories += r.trajectories;
    m.steps += r.steps;
    m.rays.push_back(std::move(r.ray));
  }
  m.paper_offset_m = m.rays[0].outermost_captured_m.value_or(0);
  double ratio = m.paper_offset_m / p.bubble_radius_m;
  m.paper_probability = ratio * ratio;
  return m;
}

namespace {

nlohmann::json opt(const std::optional<double>& v, double scale = 1) {
  return v ? nlohmann::json(*v * scale) : nlohmann::json(nullptr);
}

nlohmann::json ray_json(const MapRay& r) {
  nlohmann::json pts = nlohmann::json::array(), ts = nlohmann::json::array();
  for (const auto& q : r.points)
    pts.push_back({{"offset_um", q.offset_m * 1e6},
                   {"x_um", q.offset_m * std::cos(r.azimuth_rad) * 1e6},
                   {"y_um", q.offset_m * std::sin(r.azimuth_rad) * 1e6},
                   {"captured", q.captured},
                   {"end_reason", end_reason_name(q.end_reason)},
                   {"collision_angle_deg", opt(q.angle_deg)},
                   {"induction_time_ms", opt(q.induction_time_s, 1e3)}});
  for (const auto& t : r.transitions)
    ts.push_back({{"offset_um", t.offset_m * 1e6},
                  {"bracket_um", {t.bracket_lo_m * 1e6, t.bracket_hi_m * 1e6}},
                  {"capture", capture_name(t.capture_ends)}});
  return {{"azimuth_deg", r.azimuth_rad * 180 / std::numbers::pi},
          {"area_fraction", r.area_fraction},
          {"outermost_captured_um", opt(r.outermost_captured_m, 1e6)},
          {"transitions", ts},
          {"points", pts}};
}

}  // namespace

nlohmann::json capture_map_json(const CaptureMap& m, const Params& p, const Shape& shape) {
  nlohmann::json rays = nlohmann::json::array();
  for (const auto& r : m.rays) rays.push_back(ray_json(r));
  return {{"shape", shape.name},
          {"posture", shape.is_sphere ? nlohmann::json(nullptr) : nlohmann::json(p.posture)},
          {"theta_deg", p.contact_angle_rad * 180 / std::numbers::pi},
          {"grid",
           {{"azimuths", m.rays.size()},
            {"extent_um", m.extent_m * 1e6},
            {"scan_step_um", m.scan_step_m * 1e6},
            {"tolerance_um", m.tolerance_m * 1e6}}},
          {"captured_area_fraction", m.area_fraction},
          {"paper_critical_offset_um", m.paper_offset_m * 1e6},
          {"paper_capture_probability", m.paper_probability},
          {"bubble_radius_um", m.bubble_radius_m * 1e6},
          {"trajectories", m.trajectories},
          {"steps", m.steps},
          {"rays", rays},
          {"parameters", params_to_json(p)}};
}

}  // namespace bubbledem
