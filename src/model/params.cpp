#include "bubbledem/params.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <numbers>

#include "bubbledem/error.hpp"

namespace bubbledem {

std::string force_column(Force f) {
  return std::string("F_") + force_info(f).name + "_" + force_info(f).unit;
}

namespace {
struct Table2Row {
  double theta_deg, psi_p_mV, A_J, K_J;
};
// docs/model.md section 1, the paper's Table 2.
constexpr Table2Row kTable2[] = {
    {35.6, -28.6, 9.32e-22, 0},
    {55.4, -25.2, 8.75e-21, 2.62e-19},
    {85.7, -28.6, 9.32e-22, 0},
};
}  // namespace

void resolve_chemistry(Params& p) {
  bool complete = p.particle_potential_V && p.hamaker_J && p.hydrophobic_constant_J;
  if (complete) return;
  double theta_deg = p.contact_angle_rad * 180 / std::numbers::pi;
  for (const auto& row : kTable2) {
    if (std::abs(theta_deg - row.theta_deg) < 1e-6) {
      if (!p.particle_potential_V) p.particle_potential_V = row.psi_p_mV * 1e-3;
      if (!p.hamaker_J) p.hamaker_J = row.A_J;
      if (!p.hydrophobic_constant_J) p.hydrophobic_constant_J = row.K_J;
      return;
    }
  }
  std::ostringstream s;
  s << "chemistry.contact_angle_deg = " << theta_deg
    << " is not a row of Table 2 (35.6, 55.4, 85.7): give chemistry.particle_potential_mV, "
       "chemistry.hamaker_J and chemistry.hydrophobic_constant_J";
  throw InputError(s.str());
}

double schulze_critical_thickness_m(double theta) {
  return 23.3e-9 * std::pow(1000 * (1 - std::cos(theta)), 0.16);
}

Derived derive(const Params& p, double R) {
  Derived d;
  d.R = R;
  d.R_star = R * p.bubble_radius_m / (R + p.bubble_radius_m);
  d.mass_kg = 4.0 / 3.0 * std::numbers::pi * R * R * R * p.particle_density_kg_m3;
  d.fluid_mass_kg = 4.0 / 3.0 * std::numbers::pi * R * R * R * p.liquid_density_kg_m3;
  d.added_mass_kg = p.on(Force::added_mass) ? kAddedMassCoefficient * d.fluid_mass_kg : 0;
  d.h_L = p.lubrication_range_diameters * 2 * R;
  d.h_crit = p.critical_thickness_m ? *p.critical_thickness_m
                                    : schulze_critical_thickness_m(p.contact_angle_rad);
  d.kappa_1_m = 1 / p.debye_length_m;
  d.psi_p_V = p.particle_potential_V.value_or(0);
  d.psi_b_V = p.bubble_potential_V;
  d.A_J = p.hamaker_J.value_or(0);
  d.K_J = p.hydrophobic_constant_J.value_or(0);
  // docs/model.md force 8 (paper eq. 15 with the sign that makes eta positive).
  double ln_e = std::log(p.restitution);
  d.eta_N_s_m = -2 * ln_e * std::sqrt(d.mass_kg * p.contact_stiffness_N_m) /
                std::sqrt(std::numbers::pi * std::numbers::pi + ln_e * ln_e);
  // A runaway (step_control.hpp): 1000 x the Stokes settling speed, at least 1 mm/s's.
  const double stokes = 2.0 / 9 * std::abs(p.particle_density_kg_m3 - p.liquid_density_kg_m3) *
                        p.gravity_m_s2 * R * R / p.viscosity_Pa_s;
  d.runaway_speed_m_s = 1000 * std::max(stokes, 1e-3);
  // A free (zero-shear) interface: Reynolds' squeeze film with one no-slip wall carries a
  // quarter of the pressure of two (docs/flow.md, "Lubrication against a mobile surface").
  d.lubrication_factor = p.bubble_surface == BubbleSurface::mobile ? 0.25 : 1.0;
  return d;
}

}  // namespace bubbledem
