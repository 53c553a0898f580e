#include "run/swarm_members.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <numbers>
#include <random>
#include <tuple>

#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"

namespace bubbledem {
namespace {

constexpr int kAttemptsPerParticle = 2000;

// A uniform double in [0, 1) from the top 53 bits: the same on every platform.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Kind {
  std::string shape;
  double diameter_m, density_kg_m3;
  auto key() const { return std::tie(shape, diameter_m, density_kg_m3); }
  bool operator<(const Kind& o) const { return key() < o.key(); }
};

std::vector<Kind> particle_kinds(const Params& base, const SwarmSettings& s) {
  std::mt19937_64 draw(s.seed ^ 0x9E3779B97F4A7C15ULL);  // apart from the cloud's stream
  std::vector<Kind> out;
  for (int i = 0; i < s.count; ++i) {
    Kind k{base.shape, base.particle_diameter_m, base.particle_density_kg_m3};
    if (!s.shapes.empty()) k.shape = s.shapes[i % s.shapes.size()];
    if (!s.diameters_m.empty()) k.diameter_m = s.diameters_m[i % s.diameters_m.size()];
    if (s.diameter_max_m > 0)
      k.diameter_m = s.diameter_min_m + (s.diameter_max_m - s.diameter_min_m) * uniform(draw);
    if (!s.densities_kg_m3.empty()) k.density_kg_m3 = s.densities_kg_m3[i % s.densities_kg_m3.size()];
    out.push_back(k);
  }
  return out;
}

// compile validates the kind's parameters (its diameter against the bubble, ...).
Model compile_kind(const Params& base, const Kind& k, std::shared_ptr<const Shape>& shape) {
  Params p = base;
  set_key(p, "shape.name", k.shape, {"[swarm]", 0, "swarm.shapes"});
  p.particle_diameter_m = k.diameter_m;
  p.particle_density_kg_m3 = k.density_kg_m3;
  shape = std::make_shared<const Shape>(resolve_shape(p.shape, k.diameter_m));
  return compile(p, *shape);
}

// The lowest centre distance from the bubble's centre at release: above its lubrication range.
double lowest_release_m(const Params& p) {
  return p.bubble_radius_m + p.particle_diameter_m * (1 + p.lubrication_range_diameters);
}

// A point drawn uniformly from the seeded release region of particle i.
Eigen::Vector3d draw_point(const Params& base, const SwarmSettings& s, const Params& own,
                           std::mt19937_64& rng) {
  const double R_b = base.bubble_radius_m;
  if (s.release == "shell") {  // uniform in volume between the two spheres
    const double r_in = lowest_release_m(own);
    const double r_out = std::max(r_in, R_b + (s.shell_distance_m > 0 ? s.shell_distance_m : R_b));
    const double r = std::cbrt(std::pow(r_in, 3) + uniform(rng) * (std::pow(r_out, 3) - std::pow(r_in, 3)));
    const double cos_t = 2 * uniform(rng) - 1, phi = 2 * std::numbers::pi * uniform(rng);
    const double sin_t = std::sqrt(1 - cos_t * cos_t);
    return r * Eigen::Vector3d(sin_t * std::cos(phi), sin_t * std::sin(phi), cos_t);
  }
  const double radius = s.cloud_radius_m > 0 ? s.cloud_radius_m : R_b;
  const double height = s.cloud_height_m > 0 ? s.cloud_height_m : R_b;
  const double r = radius * std::sqrt(uniform(rng)), phi = 2 * std::numbers::pi * uniform(rng);
  return {r * std::cos(phi), r * std::sin(phi),
          base.release_height_bubble_radii * R_b + height * uniform(rng)};
}

void check_region(const Params& base, const SwarmSettings& s) {
  const double R_b = base.bubble_radius_m;
  const double radius = s.cloud_radius_m > 0 ? s.cloud_radius_m : R_b;
  const double top = base.release_height_bubble_radii * R_b + (s.cloud_height_m > 0 ? s.cloud_height_m : R_b);
  const double shell = s.shell_distance_m > 0 ? s.shell_distance_m : R_b;
  if (s.release == "cloud" && (radius > 10 * R_b || top > 100 * R_b))
    throw InputError(fmt::format(
        "[swarm]: the cloud (radius {:g} um, up to {:g} um high) is larger than the domain (within "
        "10 bubble radii of the axis, below 100 bubble radii): make swarm.cloud_radius_um or "
        "swarm.cloud_height_um smaller", radius * 1e6, top * 1e6));
  if (s.release == "shell" && shell > 9 * R_b)
    throw InputError(fmt::format("[swarm]: swarm.shell_distance_um = {:g} is larger than the domain "
                                 "(at most 9 bubble radii from the surface)", shell * 1e6));
}

// The seeded release: each particle kept at least the sum of the two reaches from every other.
std::vector<Eigen::Vector3d> seeded_release(const Params& base, const SwarmSettings& s,
                                            const std::vector<SwarmMember>& ms) {
  check_region(base, s);
  std::mt19937_64 rng(s.seed);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < s.count; ++i) {
    for (int attempt = 0;; ++attempt) {
      if (attempt == kAttemptsPerParticle)
        throw InputError(fmt::format(
            "[swarm]: the {} release region cannot hold {} particles apart (placed {}); make "
            "swarm.cloud_radius_um, swarm.cloud_height_um or swarm.shell_distance_um larger",
            s.release, s.count, i));
      const Eigen::Vector3d x = draw_point(base, s, ms[i].model.params, rng);
      bool free = true;
      for (size_t j = 0; j < out.size() && free; ++j)
        free = (x - out[j]).norm() >= ms[i].reach_m + ms[j].reach_m;
      if (free) {
        out.push_back(x);
        break;
      }
    }
  }
  return out;
}

// Normal deviates by Box-Muller from the platform-independent uniform draws.
std::vector<Eigen::Vector3d> seeded_velocities(const SwarmSettings& s) {
  std::mt19937_64 rng(s.seed ^ 0xD1B54A32D192ED03ULL);
  std::vector<Eigen::Vector3d> out(s.count);
  for (auto& v : out)
    for (int k = 0; k < 3; ++k)
      v(k) = s.velocity_sd_m_s * std::sqrt(-2 * std::log(1 - uniform(rng))) *
             std::cos(2 * std::numbers::pi * uniform(rng));
  return out;
}

void check_release(const Params& base, const std::vector<SwarmMember>& ms, const SwarmSettings& s) {
  const double R_b = base.bubble_radius_m;
  for (size_t i = 0; i < ms.size(); ++i) {
    const Eigen::Vector3d& x = ms[i].release_m;
    const double lowest = lowest_release_m(ms[i].model.params);
    if (x.norm() < lowest)
      throw InputError(fmt::format("[swarm]: particle {} is released {:g} um from the bubble's "
                                   "centre, within its lubrication range (at least {:g} um)",
                                   i, x.norm() * 1e6, lowest * 1e6));
    if (std::hypot(x.x(), x.y()) > 10 * R_b || x.z() > 100 * R_b)
      throw InputError(fmt::format("[swarm]: particle {} at ({:g}, {:g}, {:g}) um is outside the domain "
                                   "(within 10 bubble radii of the axis, below 100 bubble radii)",
                                   i, x.x() * 1e6, x.y() * 1e6, x.z() * 1e6));
    if (s.positions_m.empty()) continue;
    for (size_t j = 0; j < i; ++j)  // bounding spheres: a conservative test of the hulls
      if ((x - ms[j].release_m).norm() < ms[i].shape->circumscribed_radius_m + ms[j].shape->circumscribed_radius_m)
        throw InputError(fmt::format("swarm.positions_um: particles {} and {} overlap at release "
                                     "(their bounding spheres intersect)", j, i));
  }
}

}  // namespace

std::vector<SwarmMember> build_swarm_members(const Params& base, const SwarmSettings& s) {
  validate_swarm(s, "[swarm]");
  std::map<Kind, std::pair<Model, std::shared_ptr<const Shape>>> compiled;
  std::vector<SwarmMember> out;
  for (const Kind& k : particle_kinds(base, s)) {
    auto it = compiled.find(k);
    if (it == compiled.end()) {
      std::shared_ptr<const Shape> shape;
      Model m = compile_kind(base, k, shape);
      it = compiled.emplace(k, std::make_pair(std::move(m), shape)).first;
    }
    SwarmMember mem{it->second.second, it->second.first, {}, std::nullopt, 0};
    mem.reach_m = mem.shape->circumscribed_radius_m +
                  s.pair.lubrication_range_diameters * mem.shape->equivalent_radius_m;
    out.push_back(std::move(mem));
  }
  const auto x = s.positions_m.empty() ? seeded_release(base, s, out) : s.positions_m;
  std::vector<Eigen::Vector3d> v = s.velocities_m_s;
  if (v.empty() && s.velocity_sd_m_s > 0) v = seeded_velocities(s);
  for (size_t i = 0; i < out.size(); ++i) {
    Params& p = out[i].model.params;
    out[i].release_m = x[i];
    if (!v.empty()) out[i].velocity_m_s = v[i];
    p.x0_m = x[i].x();
    p.y0_m = x[i].y();
    if (p.release_height_bubble_radii * base.bubble_radius_m != x[i].z())  // kept when it is z
      p.release_height_bubble_radii = x[i].z() / base.bubble_radius_m;
  }
  check_release(base, out, s);
  return out;
}

}  // namespace bubbledem
