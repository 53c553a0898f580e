// Collision, attachment and collection efficiencies (efficiency.hpp, docs/flow.md).
#include "bubbledem/run/efficiency.hpp"

#include <cmath>
#include <fmt/format.h>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/flow_fields.hpp"

namespace bubbledem {
namespace {

double release_z_m(const Params& p) { return p.release_height_bubble_radii * p.bubble_radius_m; }

// The gap at which a trajectory counts as colliding.
double collision_gap_m(const Model& m) {
  return m.params.collision_gap_m.value_or(m.derived.h_crit);
}

struct Searcher {
  const Model& m;
  const EfficiencyProgress& progress;
  EfficiencyResult& out;

  // Runs to the collision gap (or film rupture, whichever comes first): did it collide?
  bool collides(double x_m, int i, int n) {
    if (progress) progress("grazing", i, n);
    RunSpec spec = run_spec_at(x_m, 0, StopAt::rupture, collision_gap_m(m));
    TrajectoryResult r = run_trajectory(m, spec);
    ++out.trajectories;
    if (r.end_reason == EndReason::numerical)  // an undecided run would bias the bisection
      throw SimulationError(fmt::format("efficiency: the run released at x0 = {:g} um failed: {}",
                                        x_m * 1e6, r.error));
    // Held on the film (e.g. by the double layer's repulsion at the stagnation point) until
    // the time or step limit: it did not collide.
    if (r.end_reason == EndReason::time_limit || r.end_reason == EndReason::step_limit)
      ++out.undecided;
    return r.end_reason == EndReason::collided || r.end_reason == EndReason::rupture;
  }
  // Runs to film rupture: captured? Also counts whether it came within the collision gap.
  bool captured(double x_m, int i, int n) {
    if (progress) progress("attachment", i, n);
    RunSpec spec = run_spec_at(x_m, 0, StopAt::rupture);
    TrajectoryResult r = run_trajectory(m, spec);
    ++out.trajectories;
    if (r.end_reason == EndReason::numerical) ++out.numerical;
    double h_min = r.samples.empty() ? INFINITY : r.samples.front().h_m;
    for (const auto& s : r.samples) h_min = std::min(h_min, s.h_m);
    if (r.captured || h_min <= collision_gap_m(m)) ++out.samples_collided;
    return r.captured;
  }
};

// The release offset whose Psi_p is `target` (Psi_p grows with x at a fixed height).
double offset_for_flux(const Model& m, double target, double hi_m) {
  double lo = 0, hi = hi_m;
  for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
    double mid = 0.5 * (lo + hi);
    (particle_flux_function_m3_s(m, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The bisection for x_g: [lo, hi] with lo colliding and hi not, to the relative tolerance.
void find_grazing(Searcher& s, const Model& m) {
  const Params& p = m.params;
  double lo = 0, hi = p.bubble_radius_m + m.circumscribed_radius_m();
  const int n = 0;  // not known in advance
  int i = 0;
  if (!s.collides(lo, i++, n)) {  // not even the axis collides: E_c = 0
    s.out.grazing_offset_m = s.out.grazing_bracket_hi_m = 0;
    return;
  }
  while (s.collides(hi, i++, n)) {
    lo = hi;
    hi *= 1.5;
    if (hi > 10 * p.bubble_radius_m)
      throw SimulationError("efficiency: offsets beyond 10 bubble radii still collide");
  }
  while (hi - lo > p.efficiency_tolerance * hi) {
    double mid = 0.5 * (lo + hi);
    (s.collides(mid, i++, n) ? lo : hi) = mid;
  }
  s.out.grazing_offset_m = lo;
  s.out.grazing_bracket_hi_m = hi;
}

}  // namespace

EfficiencyCorrelations efficiency_correlations(double R_p, double R_b, double Re) {
  EfficiencyCorrelations c;
  const double a = R_p / R_b;
  c.sutherland = 3 * a;
  c.gaudin = 1.5 * a * a;
  c.yoon_luttrell = (1.5 + 4 * std::pow(Re, 0.72) / 15) * a * a;
  c.weber_paddock = 1.5 * a * a * (1 + (3.0 / 16) * Re / (1 + 0.249 * std::pow(Re, 0.56)));
  c.gse_note = "not computed: the exact form of Dai, Dukhin, Fornasiero & Ralston (1998) could "
               "not be checked against the paper here (docs/flow.md)";
  return c;
}

double particle_flux_function_m3_s(const Model& m, double x_m) {
  const Params& p = m.params;
  const double w_s = settling_speed_m_s(p, m.derived);
  double psi = 0;
  if (m.flow)
    psi = liquid_motion(*m.flow, m.rise_velocity_m_s, p.bubble_radius_m,
                        Eigen::Vector3d(x_m, 0, release_z_m(p)))
              .psi_m3_s;
  return psi + 0.5 * w_s * x_m * x_m;
}

EfficiencyResult find_efficiency(const Model& m, const EfficiencyProgress& progress) {
  const Params& p = m.params;
  EfficiencyResult out;
  out.rise_velocity_m_s = m.rise_velocity_m_s;
  out.settling_speed_m_s = settling_speed_m_s(p, m.derived);
  out.reynolds = 2 * p.bubble_radius_m * m.rise_velocity_m_s * p.liquid_density_kg_m3 /
                 p.viscosity_Pa_s;
  out.collision_gap_m = collision_gap_m(m);
  out.release_height_m = release_z_m(p);
  out.correlations = efficiency_correlations(m.derived.R, p.bubble_radius_m, out.reynolds);
  const double approach = out.rise_velocity_m_s + out.settling_speed_m_s;
  if (!(approach > 0))
    throw InputError(fmt::format(
        "efficiency: the particles do not approach the bubble (rise velocity U = {:g} mm/s, "
        "settling speed w_s = {:g} mm/s, U + w_s must be > 0)",
        out.rise_velocity_m_s * 1e3, out.settling_speed_m_s * 1e3));
  Searcher s{m, progress, out};
  find_grazing(s, m);
  const double R_b = p.bubble_radius_m, flux_g = particle_flux_function_m3_s(m, out.grazing_offset_m);
  out.collision_efficiency = 2 * flux_g / (approach * R_b * R_b);
  out.samples = p.efficiency_samples;
  for (int k = 0; k < out.samples && out.grazing_offset_m > 0; ++k) {
    double x = offset_for_flux(m, (k + 0.5) / out.samples * flux_g, out.grazing_offset_m);
    if (s.captured(x, k, out.samples)) ++out.samples_captured;
  }
  out.attachment_efficiency =
      out.grazing_offset_m > 0 ? static_cast<double>(out.samples_captured) / out.samples : 0;
  out.collection_efficiency = out.collision_efficiency * out.attachment_efficiency;
  return out;
}

}  // namespace bubbledem
