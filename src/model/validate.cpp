// validate (params.hpp): every key's range on the typed value, then the checks across keys.
#include <cmath>
#include <fmt/format.h>

#include "bubbledem/error.hpp"
#include "bubbledem/params.hpp"
#include "model/registry.hpp"

namespace bubbledem {
namespace {

// Each key's own check (registry.cpp), the range its reader applies: one source for both.
void check_ranges(const Params& p) {
  for (const auto& k : model::keys()) k.check(p, InputSource{"", 0, k.name});
}

// What no single key can check.
void check_across_keys(const Params& p) {
  if (p.min_dt_s > p.max_dt_s)
    throw InputError(fmt::format("numerics.min_dt_s ({} s) must not exceed numerics.max_dt_s ({} s)",
                                 p.min_dt_s, p.max_dt_s));
  if (std::hypot(p.x0_m, p.y0_m) > 10 * p.bubble_radius_m)
    throw InputError(fmt::format("release.x0_um, release.y0_um = {}, {}", p.x0_m * 1e6, p.y0_m * 1e6) +
                     " um is beyond 10 bubble radii off the axis: the particle cannot reach the "
                     "bubble");
  if (!(p.particle_diameter_m < 2 * p.bubble_radius_m))
    throw InputError(fmt::format("particle.diameter_um = {:.6g} is not smaller than the bubble's "
                                 "diameter ({:.6g} um): the model is of a particle meeting a larger bubble",
                                 p.particle_diameter_m * 1e6, 2 * p.bubble_radius_m * 1e6));
  const double lowest_m = p.bubble_radius_m + p.particle_diameter_m * (1 + p.lubrication_range_diameters);
  if (p.release_height_bubble_radii * p.bubble_radius_m < lowest_m)
    throw InputError(fmt::format("release.height_bubble_radii = {}: the release point must be above "
                                 "the bubble's lubrication range, at least {} bubble radii",
                                 p.release_height_bubble_radii, lowest_m / p.bubble_radius_m));
}

}  // namespace

void validate(const Params& p) {
  check_ranges(p);
  check_across_keys(p);
}

}  // namespace bubbledem
