#include "physics/plate_laws.hpp"

#include <cmath>
#include <numbers>

#include "physics/forces.hpp"

namespace bubbledem::plate {
namespace {
using forces::kVacuumPermittivity_F_m;

// csch x, coth x and csch^2 x from e^{-x}, accurate for small x (expm1) and overflow-free.
struct Hyperbolic {
  double csch, coth, csch2, one_minus_coth;
};
Hyperbolic hyperbolic(double x) {
  double e1 = std::exp(-x), e2 = e1 * e1;
  // 1 - e^{-2x}: beyond x = 0.05 the subtraction loses under 1e-14 relative.
  double denom = x > 0.05 ? 1 - e2 : -std::expm1(-2 * x);
  return {2 * e1 / denom, (1 + e2) / denom, 4 * e2 / (denom * denom), -2 * e2 / denom};
}
}  // namespace

double van_der_waals_energy_J_m2(double A, double h) { return -A / (12 * std::numbers::pi * h * h); }
double van_der_waals_pressure_Pa(double A, double h) { return -A / (6 * std::numbers::pi * h * h * h); }

double hydrophobic_energy_J_m2(double K, double h) { return -K / (12 * std::numbers::pi * h * h); }
double hydrophobic_pressure_Pa(double K, double h) { return -K / (6 * std::numbers::pi * h * h * h); }

double double_layer_energy_J_m2(double eps_r, double kappa, double psi_p, double psi_b,
                                double h) {
  Hyperbolic f = hyperbolic(kappa * h);
  // 1 - coth x = -2 e^{-2x} / (1 - e^{-2x}): no cancellation at large x.
  return 0.5 * kVacuumPermittivity_F_m * eps_r * kappa *
         ((psi_p * psi_p + psi_b * psi_b) * f.one_minus_coth + 2 * psi_p * psi_b * f.csch);
}

double double_layer_pressure_Pa(double eps_r, double kappa, double psi_p, double psi_b,
                                double h) {
  return DoubleLayer(eps_r, kappa, psi_p, psi_b).pressure_Pa(h);
}

DoubleLayer::DoubleLayer(double eps_r, double kappa, double psi_p, double psi_b)
    : c0_(0.5 * kVacuumPermittivity_F_m * eps_r * kappa * kappa),
      kappa_(kappa),
      cross_(2 * psi_p * psi_b),
      sum_squares_(psi_p * psi_p + psi_b * psi_b) {}

double DoubleLayer::pressure_Pa(double h) const {
  auto [cross, squares] = pressure_terms_Pa(h);
  return cross + squares;
}

std::pair<double, double> DoubleLayer::energy_terms_J_m2(double h) const {
  Hyperbolic f = hyperbolic(kappa_ * h);
  return {c0_ / kappa_ * cross_ * f.csch, c0_ / kappa_ * sum_squares_ * f.one_minus_coth};
}

std::pair<double, double> DoubleLayer::pressure_terms_Pa(double h) const {
  Hyperbolic f = hyperbolic(kappa_ * h);
  return {c0_ * cross_ * f.csch * f.coth, -c0_ * sum_squares_ * f.csch2};
}

}  // namespace bubbledem::plate
