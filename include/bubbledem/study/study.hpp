#pragma once
// A study (docs/model.md section 6): base parameters and axes whose product gives the cases, each
// case a critical-offset search; plus runs at given collision angles (the paper's Figure 7).
//
// Study file (TOML): any experiment-file keys give the base parameters, and a [study] table
// the axes:
//   [study]
//   name = "paper"
//   shapes = ["sphere", "irregular-a"]      # "sphere", shipped meshes or mesh paths
//   theta_deg = [35.6, 55.4, 85.7]          # contact angles
//   postures = "all"                        # or a list of indices 0..11 (sphere: ignored)
//   film_models = ["paper", "surface"]      # optional: any axis of axis_definitions()
//   [[study.collision_runs]]                # optional
//   shape = "sphere"; theta_deg = 55.4; collision_angle_deg = 41.52
#include <optional>
#include <string>
#include <vector>

#include "bubbledem/config.hpp"
#include "bubbledem/params.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem::study {

// One axis: a list of values, each applied to the base parameters as a config key. A new
// axis (e.g. film_models -> film.model) is one more entry in axis_definitions().
struct AxisDefinition {
  std::string name;        // key in [study]: "shapes", "theta_deg", "postures"
  std::string config_key;  // "shape.name", "chemistry.contact_angle_deg", "release.posture"
  std::string column;      // CSV column: "shape", "theta_deg", "posture"
  bool ignored_for_sphere = false;  // the sphere has one case whatever this axis holds
};
const std::vector<AxisDefinition>& axis_definitions();

struct Axis {
  AxisDefinition def;
  std::vector<SettingValue> values;  // "irregular-a", 55.4, 3
  std::vector<std::string> labels;  // as shown: "irregular-a", "55.4", "3"
};

struct CollisionRun {
  std::string shape;
  double theta_deg = 0;
  double collision_angle_deg = 0;
  std::string id() const;  // "sphere/theta_deg=55.4/phi_deg=41.52"
};

struct Study {
  std::string file, name;
  Params base;
  // In case order, outermost first: shapes, theta_deg, any further axes, postures.
  std::vector<Axis> axes;
  std::vector<CollisionRun> collision_runs;
  std::vector<Shape> shapes;  // resolved, in the order of the shapes axis
  std::string hash;           // of the resolved study: a journal from another study is refused
  int shape_index(const std::string& label) const;  // -1 if not in the study
  size_t axis_index(const std::string& column) const;  // axes.size() if absent
  // A further axis: neither the shapes, theta_deg nor the postures (film_models, ...).
  bool is_further(size_t axis) const;
  // At the first value of every further axis but `except`; labels per axis, where "" (the
  // axis does not apply, e.g. edge radii for the sphere) counts as any value.
  bool at_first_values(const std::vector<std::string>& labels,
                       size_t except = static_cast<size_t>(-1)) const;
};

// Reads and checks everything (keys, shapes, angles, postures, chemistry) before anything is
// written. Throws InputError naming the file, key and value.
Study load_study(const std::string& path);

struct Case {
  int index = 0;
  std::string id;                   // "irregular-a/theta_deg=55.4/posture=3"
  std::vector<std::string> labels;  // per axis; "" where the axis is ignored (sphere)
  int shape = 0;                    // index into Study::shapes
  Params params;
  std::optional<int> guess_from;    // the case whose R_c starts this one's bracket
};

// The cases in a fixed order (axes outermost first). With critical.scan_step_um = 0 (no scan)
// a case's bracket starts from the first posture's answer (same shape and angle), and the
// first posture's from the sphere's: a fixed dependency, so results do not depend on
// scheduling. With a scan the cases are independent.
std::vector<Case> enumerate_cases(const Study& s);

// Parameters of a collision run: base, shape, angle.
Params collision_run_params(const Study& s, const CollisionRun& run);

}  // namespace bubbledem::study
