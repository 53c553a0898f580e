#include "model/registry.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <numbers>

#include "bubbledem/error.hpp"
#include "model/key_builders.hpp"

namespace bubbledem::model {
namespace {

using namespace build_keys;

Key force_switch(Force f) {
  std::string name = std::string("forces.") + force_name(f);
  int i = static_cast<int>(f);
  const bool in_flow = kForces[i].only_in_flow_by_default;
  Key k{name, "", "true | false",
        std::string("apply the ") + force_name(f) + " force" +
            (in_flow ? " (default: true in a flow, false under flow.model = \"quiescent\")" : ""),
        nullptr, nullptr, nullptr};
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    if (!n.is_boolean()) bad(where, name, "expected true or false");
    p.set_force(f, *n.value<bool>());
  };
  k.write = [=](const Params& p) { return nlohmann::json(p.on(f)); };
  k.check = [](const Params&, const InputSource&) {};  // a bool: nothing to check
  return k;
}

Key shape_key() {
  Key k{"shape.name", "", "\"sphere\" | shipped mesh name | mesh path",
        "the particle: the analytic sphere, a mesh in assets/meshes, or a mesh file", nullptr,
        nullptr, nullptr};
  k.read = [](Params& p, const toml::node& n, const InputSource& where) {
    auto s = n.value<std::string>();
    if (!n.is_string() || !s || s->empty()) bad(where, "shape.name", "expected a non-empty string");
    p.shape = *s;
  };
  k.write = [](const Params& p) { return nlohmann::json(p.shape); };
  k.check = [](const Params& p, const InputSource& where) {
    if (p.shape.empty()) bad(where, "shape.name", "expected a non-empty string");
  };
  return k;
}

Key posture_key() {
  const std::string range = "[0, " + std::to_string(kPostureCount - 1) + "]";
  Key k{"release.posture", "", range,
        "index of the release orientation in the default posture set (ignored for the sphere)",
        nullptr, nullptr, nullptr};
  auto in_range = [range](std::int64_t v, const InputSource& where) {
    if (v < 0 || v >= kPostureCount)
      bad(where, "release.posture", std::to_string(v) + " is outside the allowed range " + range);
  };
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    auto v = integer_value(n);
    if (!v) bad(where, "release.posture", "expected an integer in " + range);
    in_range(*v, where);
    p.posture = static_cast<int>(*v);
  };
  k.write = [](const Params& p) { return nlohmann::json(p.posture); };
  k.check = [=](const Params& p, const InputSource& where) { in_range(p.posture, where); };
  return k;
}

Key critical_thickness_key() {
  Key k{"film.critical_thickness_nm", "nm", "\"schulze\" or " + kPositive.text(),
        "film rupture thickness h_crit: Schulze's correlation 23.3[1000(1-cos theta)]^0.16 nm, "
        "or a fixed thickness",
        nullptr, nullptr, nullptr};
  const std::string name = "film.critical_thickness_nm";
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    if (n.is_string()) {
      if (n.value<std::string>() != "schulze")
        bad(where, name, "expected \"schulze\" or a thickness in nm");
      p.critical_thickness_m = std::nullopt;
      return;
    }
    double v = read_number(n, name, where);
    if (!kPositive.contains(v)) bad(where, name, "must be > 0 nm");
    p.critical_thickness_m = v * 1e-9;
  };
  k.write = [](const Params& p) {
    return p.critical_thickness_m ? nlohmann::json(*p.critical_thickness_m * 1e9)
                                  : nlohmann::json("schulze");
  };
  k.check = [=](const Params& p, const InputSource& where) {  // empty: "schulze"
    if (p.critical_thickness_m)
      check_si(*p.critical_thickness_m, 1e-9, kPositive, name, where, "",
               [](double v) { return fmt::format("must be > 0 nm, got {}", v); });
  };
  return k;
}

// release.orientation_quat: "posture" (use release.posture) or [w, x, y, z], normalized.
Key orientation_key() {
  const std::string name = "release.orientation_quat";
  auto nonzero = [name](const std::array<double, 4>& q, const InputSource& where) {
    double norm2 = 0;
    for (double c : q) norm2 += c * c;
    if (!(norm2 > 0)) bad(where, name, "the quaternion must be non-zero");
  };
  Key k{name, "", "\"posture\" | [w, x, y, z] (non-zero)",
        "release orientation as a quaternion body -> world; overrides release.posture", nullptr,
        nullptr, nullptr};
  k.read = [=](Params& p, const toml::node& n, const InputSource& where) {
    if (n.is_string() && n.value<std::string>() == "posture") {
      p.release_orientation_wxyz = std::nullopt;
      return;
    }
    const toml::array* a = n.as_array();
    if (!a || a->size() != 4) bad(where, name, "expected \"posture\" or [w, x, y, z]");
    std::array<double, 4> q{};
    for (size_t i = 0; i < 4; ++i) q[i] = read_number(*a->get(i), name, where);
    nonzero(q, where);
    p.release_orientation_wxyz = q;
  };
  k.write = [](const Params& p) {
    if (!p.release_orientation_wxyz) return nlohmann::json("posture");
    return nlohmann::json(*p.release_orientation_wxyz);
  };
  k.check = [=](const Params& p, const InputSource& where) {  // empty: "posture"
    if (!p.release_orientation_wxyz) return;
    for (double c : *p.release_orientation_wxyz) check_finite(c, name, where);
    nonzero(*p.release_orientation_wxyz, where);
  };
  return k;
}

std::vector<Key> build() {
  using P = Params;
  std::vector<Key> v;
  v.push_back(shape_key());
  v.push_back(number("release.x0_um", "um", &P::x0_m, 1e-6, kAny,
                     "horizontal release offset of the centre of mass along +x"));
  v.push_back(number("release.y0_um", "um", &P::y0_m, 1e-6, kAny,
                     "horizontal release offset of the centre of mass along +y (capture-map "
                     "points; critical and study search along +x with y0 = 0)"));
  v.push_back(number("release.height_bubble_radii", "R_b", &P::release_height_bubble_radii, 1,
                     Range{1, kInf, true, true}, "release height z0 of the centre of mass"));
  v.push_back(posture_key());
  v.push_back(orientation_key());
  v.push_back(number("shape.edge_radius_um", "um", &P::edge_radius_m, 1e-6, kNonNegative,
                     "film.model = \"surface\": edge and vertex rounding radius r_e of the hull "
                     "(docs/surface_model.md)"));
  v.push_back(number("particle.diameter_um", "um", &P::particle_diameter_m, 1e-6, kPositive,
                     "volume-equivalent diameter d"));
  v.push_back(number("particle.density_kg_m3", "kg/m^3", &P::particle_density_kg_m3, 1, kPositive,
                     "particle density rho_p"));
  v.push_back(number("bubble.radius_um", "um", &P::bubble_radius_m, 1e-6, kPositive,
                     "bubble radius R_b (bubble fixed at the origin)"));
  v.push_back(number("bubble.potential_mV", "mV", &P::bubble_potential_V, 1e-3, kAny,
                     "bubble surface potential psi_b"));
  v.push_back(number("liquid.density_kg_m3", "kg/m^3", &P::liquid_density_kg_m3, 1, kPositive,
                     "liquid density rho_l"));
  v.push_back(number("liquid.viscosity_Pa_s", "Pa s", &P::viscosity_Pa_s, 1, kPositive,
                     "dynamic viscosity mu"));
  v.push_back(number("liquid.surface_tension_N_m", "N/m", &P::surface_tension_N_m, 1, kPositive,
                     "surface tension sigma"));
  v.push_back(number("liquid.gravity_m_s2", "m/s^2", &P::gravity_m_s2, 1, kNonNegative,
                     "gravitational acceleration g, along -z"));
  v.push_back(number("liquid.debye_length_nm", "nm", &P::debye_length_m, 1e-9, kPositive,
                     "Debye length 1/kappa"));
  v.push_back(number("liquid.relative_permittivity", "", &P::relative_permittivity, 1, kPositive,
                     "relative permittivity of water eps_r"));
  v.push_back(number("liquid.temperature_K", "K", &P::temperature_K, 1, kPositive,
                     "temperature T (k_B T of the contact-line kinetics, tpcl.model = "
                     "\"kinetic\")"));
  v.push_back(number("chemistry.contact_angle_deg", "deg", &P::contact_angle_rad, kDeg,
                     Range{0, 180, true, true}, "contact angle theta"));
  v.push_back(optional_number("chemistry.particle_potential_mV", "mV", &P::particle_potential_V,
                              1e-3, kAny, "particle surface potential psi_p"));
  v.push_back(optional_number("chemistry.hamaker_J", "J", &P::hamaker_J, 1, kAny,
                              "Hamaker constant A_132 (positive: attractive)"));
  v.push_back(optional_number("chemistry.hydrophobic_constant_J", "J", &P::hydrophobic_constant_J,
                              1, kNonNegative, "hydrophobic force constant K_132"));
  v.push_back(number("contact.stiffness_N_m", "N/m", &P::contact_stiffness_N_m, 1, kPositive,
                     "linear contact spring k"));
  v.push_back(number("contact.restitution", "", &P::restitution, 1, Range{0, 1, true, true},
                     "coefficient of restitution e (sets the dashpot eta)"));
  v.push_back(critical_thickness_key());
  v.push_back(number("film.lubrication_range_diameters", "d", &P::lubrication_range_diameters, 1,
                     kPositive, "lubrication acts while h < h_L = this * d"));
  v.push_back(number("film.surface_force_cutoff_nm", "nm", &P::surface_force_cutoff_m, 1e-9,
                     kPositive, "surface forces use max(h, cutoff)"));
  v.push_back(choice("film.model", &P::film_model,
                     {{"paper", FilmModel::paper},
                      {"surface", FilmModel::surface},
                      {"clump", FilmModel::clump}},
                     "film forces: the paper's (R* at the closest point), surface element "
                     "integration over the rounded hull (docs/surface_model.md), or the "
                     "paper's laws per pebble of a clump of spheres, as PFC3D (docs/clump.md)"));
  v.push_back(number("clump.ratio", "", &P::clump_ratio, 1, Range{0, 1, true, false},
                     "film.model = \"clump\": bubble pack, smallest / largest pebble radius"));
  v.push_back(number("clump.distance_deg", "deg", &P::clump_distance_deg, 1,
                     Range{0, 180, true, true},
                     "film.model = \"clump\": bubble pack smoothness angle (larger: more, more "
                     "overlapping pebbles)"));
  v.push_back(choice("clump.capillary", &P::clump_capillary,
                     {{"pebble", ClumpCapillary::pebble}, {"particle", ClumpCapillary::particle}},
                     "film.model = \"clump\": capillary and pressure forces on every attached "
                     "pebble (its r_i, alpha_i: PFC's per-contact way) or once, with the "
                     "particle's R at the deepest attached pebble"));
  v.push_back(choice("clump.drag", &P::clump_drag,
                     {{"particle", ClumpDrag::particle}, {"pebble", ClumpDrag::pebble}},
                     "film.model = \"clump\": Stokes drag on the volume-equivalent sphere or "
                     "on every pebble"));
  v.push_back(choice("film.sphere_hydrodynamics", &P::sphere_hydrodynamics,
                     {{"squeeze_film", SphereHydrodynamics::squeeze_film},
                      {"exact", SphereHydrodynamics::exact}},
                     "film.model = \"surface\", the sphere: Reynolds' squeeze film and free-space "
                     "drag (the polyhedra's law) or the exact Stokes resistance in six directions"));
  v.push_back(number("film.reuse_fraction", "", &P::film_reuse_fraction, 1,
                     Range{0, 0.5, false, false},
                     "film.model = \"surface\": an integration is reused while the gap and the "
                     "pose move the local gaps by less than this fraction (0: every step)"));
  v.push_back(choice("tpcl.model", &P::tpcl_model,
                     {{"instant", TpclModel::instant}, {"kinetic", TpclModel::kinetic}},
                     "contact line after rupture: alpha follows the penetration at once, or "
                     "moves by Blake's molecular-kinetic law (docs/model.md section 12)"));
  v.push_back(number("tpcl.kappa0_1_s", "1/s", &P::tpcl_kappa0_1_s, 1, kPositive,
                     "tpcl.model = \"kinetic\": molecular jump frequency kappa0 at equilibrium"));
  v.push_back(number("tpcl.jump_length_nm", "nm", &P::tpcl_jump_length_m, 1e-9, kPositive,
                     "tpcl.model = \"kinetic\": molecular jump length lambda"));
  add_flow_keys(v);
  v.push_back(number("events.stable_alpha_rate_rad_s", "rad/s", &P::stable_alpha_rate_rad_s, 1,
                     kPositive, "E: |d alpha/dt| below this ..."));
  v.push_back(number("events.stable_duration_ms", "ms", &P::stable_duration_s, 1e-3, kPositive,
                     "... for this long"));
  v.push_back(number("run.rest_speed_um_s", "um/s", &P::rest_speed_m_s, 1e-6, kPositive,
                     "an attached particle slower than this is at rest (end)"));
  v.push_back(number("run.max_time_s", "s", &P::max_time_s, 1, kPositive,
                     "simulated-time limit"));
  v.push_back(integer("run.max_steps", &P::max_steps, 1, 1000000000000, "10^12",
                      "step budget: a run that takes this many steps ends (step_limit)"));
  v.push_back(choice("run.stop_at", &P::stop_at,
                     {{"rest", StopAt::rest}, {"E", StopAt::stable_tpcl}, {"D", StopAt::rupture}},
                     "end the run at rest (docs/model.md section 5), or early at event E or D"));
  v.push_back(choice("numerics.mode", &P::mode,
                     {{"adaptive", StepMode::adaptive}, {"fixed", StepMode::fixed}},
                     "time stepping"));
  v.push_back(number("numerics.fixed_dt_s", "s", &P::fixed_dt_s, 1, kPositive,
                     "time step in fixed mode (the paper's 1e-7 s)"));
  v.push_back(number("numerics.max_dt_s", "s", &P::max_dt_s, 1, kPositive,
                     "adaptive: largest step"));
  v.push_back(number("numerics.min_dt_s", "s", &P::min_dt_s, 1, kPositive,
                     "adaptive: smallest step"));
  v.push_back(number("numerics.gap_fraction", "", &P::gap_fraction, 1, Range{0, 1, true, false},
                     "adaptive: a closing step shrinks the gap by at most this fraction of h - h_crit (at least 0.01 h_crit)"));
  v.push_back(number("numerics.path_fraction", "R", &P::path_fraction, 1, Range{0, 1, true, false},
                     "adaptive: a step moves the particle at most this fraction of R"));
  v.push_back(number("numerics.max_rotation_rad", "rad", &P::max_rotation_rad, 1,
                     Range{0, 1, true, false}, "adaptive: largest rotation per step"));
  v.push_back(number("numerics.max_alpha_change_rad", "rad", &P::max_alpha_change_rad, 1,
                     Range{0, 1, true, false}, "adaptive: largest change of alpha per step"));
  v.push_back(number("output.sample_interval_s", "s", &P::sample_interval_s, 1, kPositive,
                     "trajectory.csv row interval (rows at every event are added)"));
  v.push_back(number("critical.tolerance_um", "um", &P::critical_tolerance_m, 1e-6, kPositive,
                     "critical offset R_c: width of the final bisection bracket (grid step)"));
  v.push_back(number("critical.start_width_um", "um", &P::critical_start_width_m, 1e-6,
                     kPositive, "critical.scan_step_um = 0 only: half-width of a bracket "
                     "started from a neighbouring case's R_c"));
  v.push_back(number("critical.scan_step_um", "um", &P::critical_scan_step_m, 1e-6, kNonNegative,
                     "step of the scan of x0 before bisecting every capture transition "
                     "(rounded to whole tolerance steps; 0: no scan, bisection assuming capture "
                     "is monotonic in x0)"));
  v.push_back(number("critical.scan_path_fraction", "R", &P::critical_scan_path_fraction, 1,
                     Range{0, 1, true, false},
                     "the scan's runs (which only classify) step at most this fraction of R "
                     "(never finer than numerics.path_fraction); runs at the search's numerics "
                     "check it at every transition"));
  v.push_back(number("critical.scan_reuse_fraction", "", &P::critical_scan_reuse_fraction, 1,
                     Range{0, 0.5, false, false},
                     "film.model = \"surface\": the scan's runs reuse an integration within this "
                     "fraction (never less than film.reuse_fraction)"));
  v.push_back(number("critical.angle_tolerance_deg", "deg", &P::collision_angle_tolerance_deg, 1,
                     kPositive, "simulate --collision-angle-deg: accepted error of phi"));
  for (int i = 0; i < kForceCount; ++i) v.push_back(force_switch(static_cast<Force>(i)));
  return v;
}

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

const std::vector<Key>& keys() {
  static const std::vector<Key> all = build();
  return all;
}

const Key* find_key(const std::string& name) {
  for (const auto& k : keys())
    if (k.name == name) return &k;
  return nullptr;
}

std::string removed_key(const std::string& name) {
  if (name == "film.lubrication_shape_gap_nm")
    return "was removed: the surface model's lubrication is now Reynolds' squeeze film at the "
           "actual gap, never a radius frozen at this gap (docs/surface_model.md section 3); "
           "its reuse between steps is set by 'film.reuse_fraction'";
  return "";
}

std::string nearest_key(const std::string& name) {
  const Key* best = nullptr;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto& k : keys()) {
    size_t d = edit_distance(name, k.name);
    // Also compare the part after the group, so "particle.diameter" finds "particle.diameter_um".
    auto dot = k.name.find('.');
    if (name.find('.') == std::string::npos && dot != std::string::npos)
      d = std::min(d, edit_distance(name, k.name.substr(dot + 1)));
    if (d < best_d) best_d = d, best = &k;
  }
  return best ? best->name : "";
}

}  // namespace bubbledem::model
