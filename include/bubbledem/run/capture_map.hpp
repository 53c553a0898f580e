#pragma once
// The capture map: the outcome of releases over the whole release plane (x0, y0) for one
// orientation, on a polar grid of rays from the bubble's axis (docs/study.md, "capture-map").
// Each ray is scanned and its transitions bisected as `critical` does along +x, with every
// run going on to E, so each point has its collision angle and induction time.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/params.hpp"
#include "bubbledem/physics/trajectory_result.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem {

struct MapPoint {
  double offset_m = 0;  // distance from the bubble's axis along the ray
  bool captured = false;
  EndReason end_reason{};
  std::optional<double> angle_deg;         // the collision angle
  std::optional<double> induction_time_s;  // t_E - t_C (captured runs that reached E)
};

struct MapTransition {
  double offset_m = 0;                        // the captured end of the bracket
  double bracket_lo_m = 0, bracket_hi_m = 0;  // adjacent grid offsets of different outcome
  bool capture_ends = true;                   // captured inside, not outside
};

struct MapRay {
  double azimuth_rad = 0;            // from +x towards +y; the release at r (cos, sin) * offset
  std::vector<MapPoint> points;      // every run on the ray (scan and bisection), by offset
  std::vector<MapTransition> transitions;  // inner to outer
  double area_fraction = 0;          // this ray's capture_probability, as critical's
  std::optional<double> outermost_captured_m;
};

struct CaptureMap {
  std::vector<MapRay> rays;         // at azimuths 2 pi i / N
  double extent_m = 0;              // the rays' length: R_b + R_circ, rounded up to the grid
  double bubble_radius_m = 0;
  double scan_step_m = 0, tolerance_m = 0;
  // The captured area over pi R_b^2: each ray stands for its wedge of the plane, so this is the
  // mean of the rays' area fractions.
  double area_fraction = 0;
  // The paper's R_c: the outermost captured offset along +x (ray 0), and (R_c/R_b)^2.
  double paper_offset_m = 0, paper_probability = 0;
  int trajectories = 0;
  long steps = 0;
};

struct CaptureMapOptions {
  int azimuths = 36;
  int jobs = 1;
  // Called after each finished ray with (rays done, total), from the worker threads.
  std::function<void(int, int)> ray_done;
};

// Throws InputError when critical.scan_step_um is 0 (a map needs the scan), when the release
// from the axis never reached the bubble (time limit too short), or when azimuths < 1.
CaptureMap compute_capture_map(const Params& p, const Shape& shape, const CaptureMapOptions& o);

// capture_map.json: the grid, every point's outcome, collision angle and induction time, the
// transitions per ray, the captured area fraction and the paper's R_c, and the parameters.
nlohmann::json capture_map_json(const CaptureMap& m, const Params& p, const Shape& shape);

}  // namespace bubbledem
