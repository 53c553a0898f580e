#include "physics/forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bubbledem::forces {
namespace {

// exp(-x) is 0 and expm1(-2x) is -1 in double precision for every x above this (the smallest
// subnormal is e^-744.4).
constexpr double kExpUnderflowArgument = 746;

}  // namespace

double gravity_z_N(double R, double rho_p, double g) {
  return -4.0 / 3.0 * std::numbers::pi * R * R * R * rho_p * g;
}

double buoyancy_z_N(double R, double rho_l, double g, double alpha) {
  double c = std::cos(alpha);
  return std::numbers::pi * R * R * R * rho_l * g * (2 + 3 * c - c * c * c) / 3.0;
}

double stokes_drag_coefficient_N_s_m(double mu, double R) { return 6 * std::numbers::pi * mu * R; }

double rotational_drag_coefficient_N_m_s(double mu, double R) { return 8 * std::numbers::pi * mu * R * R * R; }

double lubrication_coefficient_N_s_m(double mu, double R_star, double h, double h_s, double h_L) {
  if (h >= h_L) return 0;
  return 6 * std::numbers::pi * mu * R_star * R_star * (1 / h_s - 1 / h_L);
}

double van_der_waals_N(double A, double R_star, double h_s) {
  return -A * R_star / (6 * h_s * h_s);
}

double double_layer_N(double eps_r, double R_star, double kappa, double psi_p, double psi_b,
                      double h_s) {
  // Beyond kappa h = 746, e^{-kappa h} underflows to 0 and 1 - e^{-2 kappa h} rounds to 1: the
  // values exp and expm1 return there, without calling them (a clump's far pebbles).
  const bool underflows = kappa * h_s > kExpUnderflowArgument;
  double e1 = underflows ? 0.0 : std::exp(-kappa * h_s), e2 = e1 * e1;
  double denom = underflows ? 1.0 : -std::expm1(-2 * kappa * h_s);  // 1 - e^{-2 kappa h}
  double p_prime = -2 * kappa * e1 / denom;
  double q_prime = 2 * kappa * e2 / denom;
  return -std::numbers::pi * kVacuumPermittivity_F_m * eps_r * R_star *
         (2 * psi_p * psi_b * p_prime + (psi_p * psi_p + psi_b * psi_b) * q_prime);
}

double hydrophobic_N(double K, double R_star, double h_s) {
  return -K * R_star / (6 * h_s * h_s);
}

double contact_spring_N(double k, double h) { return h < 0 ? -k * h : 0; }

double capillary_N(double R, double sigma, double alpha, double theta) {
  return -2 * std::numbers::pi * R * sigma * std::sin(alpha) * std::sin(theta - alpha);
}

double capillary_stiffness_N_m(double sigma, double alpha, double theta) {
  double s = std::sin(alpha);
  if (s < 1e-12) return 0;
  return -2 * std::numbers::pi * sigma * std::sin(theta - 2 * alpha) / s;
}

double pressure_N(double R, double sigma, double R_b, double rho_l, double g, double H,
                  double alpha) {
  double s = std::sin(alpha);
  return std::numbers::pi * R * R * s * s * (2 * sigma / R_b - rho_l * g * H);
}

double central_angle_rad(double delta_prime, double R) {
  if (delta_prime <= 0) return 0;
  return std::acos(std::clamp(1 - delta_prime / R, -1.0, 1.0));
}

}  // namespace bubbledem::forces
