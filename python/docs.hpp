#pragma once
// The module's docstrings (python/bubbledem.pyi carries the same signatures with types).
namespace bubbledem::python::docs {

inline constexpr const char* module = R"(bubbledem: a particle meets an air bubble in froth flotation.

The library behind the `bubbledem` command line: the same parameters (config keys, with their
units in their names), the same runs, bit for bit, and the same files. Bad keys or values raise
ValueError with the command line's message. The work runs without the GIL; critical() and
study() use all cores. See docs/python.md.)";

inline constexpr const char* simulate = R"(Run one particle-bubble trajectory (`bubbledem simulate`).

Applied over the defaults in the command line's order: the experiment file (TOML), then the
shortcuts shape (shape.name: "sphere", a shipped mesh such as "irregular-e", or a mesh path),
theta_deg (chemistry.contact_angle_deg; 35.6, 55.4 or 85.7 select that row of Table 2),
x0_um (release.x0_um), posture (release.posture, 0..11), then settings, a dict of config keys
to values in the keys' units, e.g. {"film.model": "surface", "particle.diameter_um": 80}
(`bubbledem.config_defaults()` lists them). Raises ValueError for a bad key or value (the
message is the command line's for the same --set) and TypeError for a value of another type
than bool, int, float, str or a list of them. Returns a Run.)";

inline constexpr const char* run = R"(One trajectory: .summary, .trajectory, .to_pandas(), .save(dir).)";
inline constexpr const char* run_summary = R"(summary.json as a dict: outcome, collision angle, induction time, event times and speeds, steps, wall time and the resolved parameters (a new dict each time).)";
inline constexpr const char* run_trajectory = R"(trajectory.csv as a dict of numpy arrays, one per column, in its order: float64 columns (t_s, x_m, ..., alpha_deg, F_<force>_N of the forces on), stage (int64), attached (bool), event (str: "A", "B", "C+D", ... or ""). Full double precision (the CSV holds 10 significant digits). The same dict each time.)";
inline constexpr const char* run_to_pandas = R"(The trajectory as a pandas.DataFrame (needs pandas; Debian: python3-pandas).)";
inline constexpr const char* run_save = R"(Write trajectory.csv, summary.json and experiment.toml to dir, as `bubbledem simulate --out dir` does (the directory is created; files replaced atomically).)";

inline constexpr const char* critical = R"(The critical release offset of one case (`bubbledem critical`): the critical.json dict.

Keywords as simulate() (no x0_um: the search finds it); posture: None (release.posture), an
index 0..11, or "all" for the 12 postures with means, "std" and "per_posture" (the sphere has
one). jobs: threads for posture="all" (0: all hardware threads; results do not depend on it).)";

inline constexpr const char* shape = R"(Shape descriptors of a mesh (`bubbledem shape --json`): a dict.

path_or_name: a mesh file (OBJ, STL, PLY, ...) or a shipped name such as "irregular-a".
diameter_um: scale the hull to this volume-equivalent diameter (lengths then in um); default:
the file's units. postures: also list the 12 release postures.)";

inline constexpr const char* config_defaults = R"(Every config key: {key: {"default", "unit", "allowed", "meaning"}}, in the order of `bubbledem config --defaults`; defaults as Python values in the keys' units.)";
inline constexpr const char* config = R"(The resolved parameters for these inputs (what a run's summary holds under "parameters"): {key: value}. Keywords as simulate(). Raises ValueError as simulate() does.)";

inline constexpr const char* study = R"(Run a study file (`bubbledem study PATH --out OUT`): returns {"cases", "resumed", "trajectories", "steps", "jobs"}.

Writes study.csv, summary.csv, report.md, study.json and journal.jsonl to out, byte-identical for
any jobs (0: all hardware threads); rerun with the same out to resume. progress: a callable
progress(done, total) or an object with update(n) such as a tqdm bar (its total is set); called
after each case, one call at a time, instead of the log lines. An exception raised by it stops
the study after the running cases (they are journaled) and is raised again.)";

inline constexpr const char* swarm = R"(Run many particles against the bubble at once (`bubbledem swarm EXPERIMENT`): returns a Swarm.

experiment: a TOML file with a [swarm] table (count, seed, positions_um or a seeded cloud,
shapes, diameters_um, the pair keys; docs/swarm.md). settings: a dict of config keys applied
after the file, as --set: "swarm.KEY" to the [swarm] table (e.g. {"swarm.count": 20,
"run.max_time_s": 0.05}), the others to every particle. progress: a callable
progress(t_s, captured, active), called about every 1 % of run.max_time_s of simulated time
instead of the log lines; an exception raised by it stops the swarm and is raised again.
A particle that fails numerically ends "numerical" in its summary and the others go on (the
command line exits 3 after writing; here check summary["particles"][i]["end_reason"]).)";
inline constexpr const char* swarm_class = R"(A swarm's run: .summary, .series, .particles, .save(dir).)";
inline constexpr const char* swarm_summary = R"(swarm.json as a dict: every particle's summary (with id, detachments, residual_force_N), the captured count and fraction, the coverage, detachments, the series, the cost, the resolved parameters and the [swarm] settings (a new dict each time).)";
inline constexpr const char* swarm_series = R"(series.csv as a dict of numpy arrays: t_s, captured_fraction, coverage_fraction (float64); captured, detachments, active, pairs_in_range, contacts (int64). The same dict each time.)";
inline constexpr const char* swarm_particles = R"(Every particle's trajectory as a list of Run, in the swarm's order (Run.summary is its summary without the swarm's id, detachments and residual force; Run.save writes simulate's files for it). The same list each time.)";
inline constexpr const char* swarm_save = R"(Write swarm.json, series.csv, trajectories.csv and experiment.toml to dir, as `bubbledem swarm --out dir` does; vtk=True also writes dir/vtk/swarm.pvd, snapshots at least vtk_interval_ms of simulated time apart (as --vtk, --vtk-interval-ms).)";

inline constexpr const char* efficiency = R"(The collision, attachment and collection efficiencies (`bubbledem efficiency`): the efficiency.json dict.

Keywords as simulate() (no x0_um: the search varies it): E_c from the grazing offset found by
bisection, E_a from efficiency.samples release offsets uniform in the particle's flux, E =
E_c E_a, the bubble's Reynolds number, the Sutherland, Gaudin, Yoon-Luttrell and
Weber-Paddock correlations (flow.model, bubble.rise_velocity_mm_s, efficiency.*; docs/flow.md).
progress: a callable progress(phase, index, total) called before every trajectory instead of
the log lines (phase "grazing" or "attachment", index from 0, total 0 during the bisection);
an exception raised by it stops the search and is raised again.)";

}  // namespace bubbledem::python::docs
