#pragma once
// The [swarm] table of an experiment file (docs/swarm.md): how many particles, where they
// start, what they are made of, and how they act on each other. Everything else in the file
// is an ordinary experiment (Params) and applies to every particle.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace bubbledem {

enum class PairContactModel { linear, hertz };

// Particle-particle interaction (physics/pair_contact.hpp has the laws).
struct PairSettings {
  PairContactModel contact = PairContactModel::linear;
  double stiffness_N_m = 1;         // linear: normal spring constant k_n
  double youngs_modulus_Pa = 1e8;   // hertz: E of both particles
  double poisson_ratio = 0.25;      // hertz: nu of both particles
  double restitution = 0.5;         // normal coefficient of restitution e (0 < e <= 1)
  double friction_coefficient = 0.3;  // Coulomb mu (0: frictionless)
  // The tangential spring of Cundall & Strack (1979), its stretch kept per contact: static
  // friction holds a tangential load below mu f_n without creep. Off: friction is a viscous
  // force capped at mu f_n (no static friction; none at all for an elastic contact, e = 1).
  bool tangential_spring = true;
  // linear: k_t / k_n. 2/7 gives a sphere pair's tangential oscillation (the contact point's
  // effective mass 2 m*/7, rotation included) the normal one's period. Hertz uses Mindlin's
  // no-slip k_t = 8 G* sqrt(R* delta) instead.
  double tangential_stiffness_ratio = 2.0 / 7.0;
  // A contact's step is at most its period pi sqrt(m*/k) over this (docs/swarm.md: the
  // restitution's error falls as 1/steps_per_contact).
  double steps_per_contact = 20;
  // Pairwise lubrication: on for surface gaps below range_diameters x the pair's smaller
  // equivalent diameter, its gap kept at least min_gap_m (surface roughness).
  bool lubrication = true;
  double lubrication_range_diameters = 0.1;
  double lubrication_min_gap_m = 10e-9;
};

struct SwarmSettings {
  int count = 0;               // N > 0
  std::uint64_t seed = 1;      // the cloud, the draws from ranges
  // Release positions of the centres of mass (bubble centre at the origin), one per particle;
  // empty: the seeded cloud.
  std::vector<Eigen::Vector3d> positions_m;
  // Their velocities at release, one per particle; empty: each as `simulate` releases it (at
  // rest in quiescent liquid, with the liquid in a flow).
  std::vector<Eigen::Vector3d> velocities_m_s;
  // The seeded release without positions_um: "cloud", a vertical cylinder on the bubble's
  // axis, its bottom at the experiment's release height (release.height_bubble_radii); or
  // "shell", a spherical shell around the bubble from the lubrication range out to
  // shell_distance_m from its surface (the set-up of Gao et al. 2014 and Moreno-Atanasio 2013).
  std::string release = "cloud";
  double cloud_radius_m = 0;   // 0: the bubble radius
  double cloud_height_m = 0;   // 0: the bubble radius
  double shell_distance_m = 0; // 0: the bubble radius
  // Without velocities_mm_s: each component of each release velocity drawn from a normal
  // distribution of this standard deviation (seeded; 0: as simulate releases it).
  double velocity_sd_m_s = 0;
  // Per particle, cycled over the particles in order (empty: the experiment's value).
  std::vector<std::string> shapes;
  std::vector<double> diameters_m;
  std::vector<double> densities_kg_m3;
  // Instead of diameters_m: drawn uniformly from [min, max] with the seed (both 0: unused).
  double diameter_min_m = 0, diameter_max_m = 0;
  PairSettings pair;
  double sample_interval_s = 1e-3;  // the time series of swarm.json
};

}  // namespace bubbledem

#include <toml++/toml.h>

#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/params.hpp"

namespace bubbledem {

// One [swarm] key (file syntax: a TOML value; units in the name, docs/swarm.md lists them).
// Throws InputError naming `where`, the key and what is allowed.
void set_swarm_key(SwarmSettings& s, const std::string& key, const toml::node& value,
                   const InputSource& where);
// Checks across keys (positions_um and velocities_mm_s against count, a diameter range's order); throws InputError.
void validate_swarm(const SwarmSettings& s, const std::string& where);

// An experiment file with a [swarm] table: the base Params from every other key (over the
// defaults, as an experiment file), the swarm's from [swarm]; then the "key=value"
// assignments (--set): swarm.KEY to the swarm, others to the base. Validated; the chemistry
// resolved; `settings` (Python's typed values) are applied after the assignments in the same
// way. Throws InputError.
struct SwarmExperiment {
  Params base;
  SwarmSettings swarm;
};
SwarmExperiment load_swarm_experiment(const std::string& path,
                                      const std::vector<std::string>& assignments,
                                      const TypedSettings& settings = {});

}  // namespace bubbledem
