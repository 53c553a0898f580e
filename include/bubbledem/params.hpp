#pragma once
// Every setting of a simulation, in SI units. The external names (config keys) carry
// their units and are defined, with defaults and ranges, in src/model/registry.cpp.
#include <array>
#include <iterator>
#include <optional>
#include <string>
#include <numbers>

namespace bubbledem {

// The force laws of docs/model.md section 3, in its order, then the flow's Maxey-Riley forces
// (docs/flow.md, "Forces in a flow"); each can be switched off. kForces below is their table:
// every list of forces (config keys, CSV columns, defaults) comes from it.
enum class Force {
  gravity,
  buoyancy,
  drag,
  lubrication,
  van_der_waals,
  double_layer,
  hydrophobic,
  contact,
  capillary,
  pressure,
  fluid_acceleration,  // the undisturbed flow's force m_f Du/Dt
  added_mass,          // C_A m_f (Du/Dt - dv/dt), C_A = 1/2
  count
};

struct ForceInfo {
  Force force;
  const char* name;  // forces.<name> in a config; trajectory.csv's F_<name>_<unit>
  bool on_by_default;
  const char* unit;  // of its column (its normal component)
  // On by default only in a flow (flow.model other than "quiescent", where the paper's model
  // has no such force); given explicitly, the switch holds in any flow model.
  bool only_in_flow_by_default = false;
};

inline constexpr ForceInfo kForces[] = {
    {Force::gravity, "gravity", true, "N"},
    {Force::buoyancy, "buoyancy", true, "N"},
    {Force::drag, "drag", true, "N"},
    {Force::lubrication, "lubrication", true, "N"},
    {Force::van_der_waals, "van_der_waals", true, "N"},
    {Force::double_layer, "double_layer", true, "N"},
    {Force::hydrophobic, "hydrophobic", true, "N"},
    {Force::contact, "contact", true, "N"},
    {Force::capillary, "capillary", true, "N"},
    {Force::pressure, "pressure", true, "N"},
    {Force::fluid_acceleration, "fluid_acceleration", true, "N", true},
    {Force::added_mass, "added_mass", true, "N", true},
};
constexpr int kForceCount = static_cast<int>(std::size(kForces));
static_assert(kForceCount == static_cast<int>(Force::count), "kForces: one row per Force");
static_assert([] {
  for (int i = 0; i < kForceCount; ++i)
    if (kForces[i].force != static_cast<Force>(i)) return false;
  return true;
}(), "kForces: in the order of Force");

constexpr const ForceInfo& force_info(Force f) { return kForces[static_cast<int>(f)]; }
constexpr const char* force_name(Force f) { return force_info(f).name; }
// Its trajectory.csv column: "F_gravity_N".
std::string force_column(Force f);

// The size of the default posture set (geometry/postures.hpp): release.posture is 0..11.
constexpr int kPostureCount = 12;

enum class StepMode { adaptive, fixed };
enum class StopAt { rest, stable_tpcl, rupture };  // "rest" | "E" | "D"
// film.model: "paper" (docs/model.md, the default) | "surface" (docs/surface_model.md: surface
// element integration over the rounded hull, lubrication with the local gap geometry) |
// "clump" (docs/clump.md: the paper's laws per pebble of a clump of spheres, as PFC3D).
enum class FilmModel { paper, surface, clump };
// clump.capillary: after a pebble's film ruptures, the capillary and pressure forces act on
// every attached pebble with its own r_i and alpha_i ("pebble", the default: what PFC's
// per-contact models do), or once, with the particle's R and the deepest attached pebble's
// penetration ("particle": a particle has one contact line). docs/clump.md.
enum class ClumpCapillary { pebble, particle };
// clump.drag: Stokes drag on the volume-equivalent sphere ("particle", as every shape) or on
// every pebble at its own centre ("pebble", as PFC's fluid coupling applies it to balls).
enum class ClumpDrag { particle, pebble };
// film.sphere_hydrodynamics (film.model = "surface", the analytic sphere): Reynolds' squeeze film
// at the real gap plus free-space Stokes drag ("squeeze_film", the default: the polyhedra's
// law, so that the shape effect compares one law) or the exact Stokes resistance in all six
// directions ("exact", docs/hydrodynamics.md section 6).
enum class SphereHydrodynamics { squeeze_film, exact };
// tpcl.model: "instant" (docs/model.md section 4, the default: alpha follows the penetration
// at once) | "kinetic" (section 12: Blake's molecular-kinetic law drives the contact line).
enum class TpclModel { instant, kinetic };
// flow.model (docs/flow.md): the liquid's flow past the bubble in its frame. "quiescent" (the
// default, the paper's: no flow) | the analytic "stokes", "hadamard", "potential" | "computed"
// (the Navier-Stokes solution; make_flow refuses it where this build has no solver).
enum class FlowModel { quiescent, stokes, hadamard, potential, computed };
// bubble.surface: no slip ("immobile", the default) or zero shear stress ("mobile", clean).
enum class BubbleSurface { immobile, mobile };

// kForces' defaults, as Params::forces_on.
constexpr std::array<bool, kForceCount> default_forces_on() {
  std::array<bool, kForceCount> on{};
  for (int i = 0; i < kForceCount; ++i) on[i] = kForces[i].on_by_default;
  return on;
}

// Defaults are written as (value in the key's unit) * (unit in SI), exactly as a key is read,
// so that a run's written experiment.toml repeats it bit for bit.
struct Params {
  // Shape and release.
  std::string shape = "sphere";  // "sphere", a shipped mesh name, or a mesh path
  double x0_m = 0;               // release offset along +x
  double y0_m = 0;               // release offset along +y (the capture map's release plane)
  double release_height_bubble_radii = 3;  // z0 = this * R_b
  int posture = 0;                         // index into the default posture set
  // release.orientation_quat = [w, x, y, z]: overrides the posture when given (body -> world).
  std::optional<std::array<double, 4>> release_orientation_wxyz;
  // shape.edge_radius_um: the hull's edges and vertices are rounded by this radius r_e in the
  // surface film model (the particle is hull + ball(r_e)); ignored by the paper model.
  double edge_radius_m = 2 * 1e-6;

  // Particle, bubble, liquid.
  double particle_diameter_m = 100 * 1e-6;
  double particle_density_kg_m3 = 3300;
  double bubble_radius_m = 500 * 1e-6;
  double bubble_potential_V = -45 * 1e-3;
  double liquid_density_kg_m3 = 1000;
  double viscosity_Pa_s = 1e-3;
  double surface_tension_N_m = 0.072;
  double gravity_m_s2 = 9.8;
  double debye_length_m = 96 * 1e-9;
  double relative_permittivity = 78.5;
  double temperature_K = 298.15;  // liquid.temperature_K: k_B T of the contact-line kinetics

  // Chemistry (docs/model.md Table 2 supplies these for its three contact angles).
  double contact_angle_rad = 55.4 * (std::numbers::pi / 180);
  std::optional<double> particle_potential_V;
  std::optional<double> hamaker_J;
  std::optional<double> hydrophobic_constant_J;

  // Contact spring-dashpot.
  double contact_stiffness_N_m = 1;
  double restitution = 0.2;

  // Film.
  std::optional<double> critical_thickness_m;  // empty: Schulze's correlation
  double lubrication_range_diameters = 1;      // h_L = this * d
  double surface_force_cutoff_m = 0.5 * 1e-9;
  FilmModel film_model = FilmModel::paper;
  // film.reuse_fraction (surface model): an integration is reused while the gap and the pose
  // relative to the bubble move its local gaps by less than this fraction (SeiCache).
  double film_reuse_fraction = 0.02;
  // film.model = "clump" (docs/clump.md): the bubble pack of a mesh (PFC's `bubblepack ratio
  // distance`, Itasca's tutorial values) and the choices PFC leaves open.
  double clump_ratio = 0.3;
  double clump_distance_deg = 120;
  ClumpCapillary clump_capillary = ClumpCapillary::pebble;
  ClumpDrag clump_drag = ClumpDrag::particle;
  SphereHydrodynamics sphere_hydrodynamics = SphereHydrodynamics::squeeze_film;

  // The bubble's flow (docs/flow.md).
  FlowModel flow_model = FlowModel::quiescent;
  std::optional<double> rise_velocity_m_s;  // empty: "terminal" (terminal_rise_velocity_m_s)
  BubbleSurface bubble_surface = BubbleSurface::immobile;
  // efficiency (run/efficiency.hpp): the collision gap (empty: h_crit), the number of offsets
  // sampled for E_a, and the bisection's relative tolerance on the grazing offset.
  std::optional<double> collision_gap_m;
  int efficiency_samples = 16;
  double efficiency_tolerance = 1e-3;

  // Contact line after rupture (docs/model.md section 12).
  TpclModel tpcl_model = TpclModel::instant;
  double tpcl_kappa0_1_s = 1e5;             // molecular jump frequency at equilibrium
  double tpcl_jump_length_m = 1 * 1e-9;     // molecular jump length lambda

  // Events and end of run.
  double stable_alpha_rate_rad_s = 1;
  double stable_duration_s = 1 * 1e-3;
  double rest_speed_m_s = 1 * 1e-6;
  double max_time_s = 2;
  long max_steps = 10000000;
  StopAt stop_at = StopAt::rest;

  // Numerics.
  StepMode mode = StepMode::adaptive;
  double fixed_dt_s = 1e-7;
  double max_dt_s = 5e-5;
  double min_dt_s = 1e-9;
  double gap_fraction = 0.02;     // a step closes at most this fraction of the gap
  double path_fraction = 2e-3;    // a step moves at most this fraction of R
  double max_rotation_rad = 5e-3; // per step
  double max_alpha_change_rad = 2e-3;

  // Output.
  double sample_interval_s = 1e-4;

  // Critical-offset search (docs/model.md section 6). The bisection runs on a grid of
  // critical_tolerance_m, so its answer does not depend on where the bracket started;
  // 0.25 um is about 0.03 deg of collision angle (dphi/dx0 ~ 0.13 deg/um for the sphere).
  double critical_tolerance_m = 0.25e-6;
  double critical_start_width_m = 8e-6;  // half-width of a bracket started from a guess
  // The coarse scan of the release line before the bisections (docs/study.md): every
  // transition between captured and not captured is bisected, so capture need not be
  // monotonic in x0. Rounded to a whole number of tolerance steps; 0: no scan, bisection
  // over the whole range assuming capture is monotonic (the paper's assumption).
  double critical_scan_step_m = 10 * 1e-6;
  // The scan's runs only classify: they step with coarser numerics (a step moves at most
  // critical_scan_path_fraction R; the surface model reuses an integration within
  // critical_scan_reuse_fraction), never finer than the search's own. The scan is accepted when
  // runs at the search's numerics agree with it at both ends of the line and of each of its
  // transitions; else the line is scanned again at the search's numerics (docs/study.md).
  // Equal to numerics.path_fraction and film.reuse_fraction: one scan at the search's numerics.
  double critical_scan_path_fraction = 0.01;
  double critical_scan_reuse_fraction = 0.05;
  double collision_angle_tolerance_deg = 0.01;  // simulate --collision-angle-deg

  std::array<bool, kForceCount> forces_on = default_forces_on();
  // Which forces.* switches were given (a file, --set, by hand): a force that is on by default
  // only in a flow is off under "quiescent" unless its switch was given.
  std::array<bool, kForceCount> forces_given{};
  bool on(Force f) const {
    const int i = static_cast<int>(f);
    return forces_on[i] && (!kForces[i].only_in_flow_by_default || forces_given[i] ||
                            flow_model != FlowModel::quiescent);
  }
  // Sets a switch as a config file does.
  void set_force(Force f, bool on) {
    forces_on[static_cast<int>(f)] = on;
    forces_given[static_cast<int>(f)] = true;
  }
};

// A sphere's added-mass coefficient C_A (Maxey & Riley 1983; docs/flow.md), also used for a
// polyhedron's volume-equivalent sphere.
inline constexpr double kAddedMassCoefficient = 0.5;

// Derived quantities every part of the model uses; computed once from Params.
struct Derived {
  double R = 0;            // particle equivalent radius
  double R_star = 0;       // R R_b / (R + R_b)
  double mass_kg = 0;
  // The liquid displaced, rho_l V (the volume-equivalent sphere's), and the added mass C_A m_f
  // with C_A = 1/2 (the sphere's; for a polyhedron its volume-equivalent sphere's), 0 with
  // forces.added_mass off (docs/flow.md).
  double fluid_mass_kg = 0;
  double added_mass_kg = 0;
  // The translational inertia: the particle's mass plus the added mass (0 when it is off).
  double inertial_mass_kg() const { return mass_kg + added_mass_kg; }
  double h_L = 0;          // lubrication range
  double h_crit = 0;       // film rupture thickness
  double kappa_1_m = 0;    // inverse Debye length
  double psi_p_V = 0, psi_b_V = 0, A_J = 0, K_J = 0;
  double eta_N_s_m = 0;    // contact dashpot
  double runaway_speed_m_s = 0;  // a faster particle ends its run as numerical
  // Lubrication against the bubble: 1 for a no-slip surface, 1/4 for a mobile one (docs/flow.md).
  double lubrication_factor = 1;
};

// Throws InputError unless p is a valid parameter set, with the key and its value in the key's
// unit: every key's range (the config reader's own, src/model/registry.cpp, on the typed
// value), then the checks across keys that no single key can make. compile() runs it first, so
// a Params filled by hand is checked as a file is; the readers run it once all settings are
// applied. The flow's checks need the physics (compile's make_flow, check_flow).
void validate(const Params& p);

// Fills in the chemistry from Table 2 where the contact angle is one of its rows; throws
// InputError when the angle is another and the chemistry was not given.
void resolve_chemistry(Params& p);
Derived derive(const Params& p, double equivalent_radius_m);

// Schulze's correlation, docs/model.md section 4: h_crit = 23.3 [1000 (1 - cos theta)]^0.16 nm.
double schulze_critical_thickness_m(double contact_angle_rad);

}  // namespace bubbledem
