#include "bubbledem/physics/plate_laws.hpp"

#include <cmath>

#include "bubbledem/physics/forces.hpp"

namespace bubbledem::plate {
namespace {
using forces::kPi;
using forces::kVacuumPermittivity_F_m;

// csch x, coth x and csch^2 x from e^{-x}, accurate for small x (expm1) and overflow-free.
struct Hyperbolic {
  double csch, coth, csch2, one_minus_coth;
};
Hyperbolic hyperbolic(double x) {
  double e1 = std::exp(-x), e2 = e1 * e1;
  double denom = -std::expm1(-2 * x);  // 1 - e^{-2x}
  return {2 * e1 / denom, (1 + e2) / denom, 4 * e2 / (denom * denom), -2 * e2 / denom};
}
}  // namespace

double van_der_waals_energy_J_m2(double A, double h) { return -A / (12 * kPi * h * h); }
double van_der_waals_pressure_Pa(double A, double h) { return -A / (6 * kPi * h * h * h); }

double hydrophobic_energy_J_m2(double K, double h) { return -K / (12 * kPi * h * h); }
double hydrophobic_pressure_Pa(double K, double h) { return -K / (6 * kPi * h * h * h); }

double double_layer_energy_J_m2(double eps_r, double kappa, double psi_p, double psi_b,
                                double h) {
  Hyperbolic f = hyperbolic(kappa * h);
  // 1 - coth x = -2 e^{-2x} / (1 - e^{-2x}): no cancellation at large x.
  return 0.5 * kVacuumPermittivity_F_m * eps_r * kappa *
         ((psi_p * psi_p + psi_b * psi_b) * f.one_minus_coth + 2 * psi_p * psi_b * f.csch);
}

double double_layer_pressure_Pa(double eps_r, double kappa, double psi_p, double psi_b,
                                double h) {
  Hyperbolic f = hyperbolic(kappa * h);
  return 0.5 * kVacuumPermittivity_F_m * eps_r * kappa * kappa *
         (2 * psi_p * psi_b * f.csch * f.coth - (psi_p * psi_p + psi_b * psi_b) * f.csch2);
}

}  // namespace bubbledem::plate
