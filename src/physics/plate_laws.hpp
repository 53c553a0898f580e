#pragma once
#include <utility>
// The three surface-force laws in their plate-plate form: interaction energy per unit area
// E(h) (J/m^2) of two parallel half-spaces at gap h, and the disjoining pressure
// P(h) = -dE/dh (Pa, positive repels). Surface element integration (sei.hpp) sums P over
// the particle's surface elements, each at its own gap. Derjaguin's approximation turns
// them back into docs/model.md's forces 5-7: two spheres of reduced radius R* interact with
// F(h) = 2 pi R* E(h) (docs/surface_model.md, section 2).
namespace bubbledem::plate {

// van der Waals: E = -A / (12 pi h^2); P = -dE/dh = -A / (6 pi h^3).
// Derjaguin: 2 pi R* E = -A R* / (6 h^2), docs/model.md force 5.
double van_der_waals_energy_J_m2(double A, double h);
double van_der_waals_pressure_Pa(double A, double h);

// Power-law hydrophobic: E = -K / (12 pi h^2); P = -K / (6 pi h^3).
// Derjaguin: 2 pi R* E = -K R* / (6 h^2), docs/model.md force 7.
double hydrophobic_energy_J_m2(double K, double h);
double hydrophobic_pressure_Pa(double K, double h);

// Constant-potential double layer (Hogg-Healy-Fuerstenau, plate-plate):
//   E = (eps0 eps_r kappa / 2) [(psi_p^2 + psi_b^2)(1 - coth kh) + 2 psi_p psi_b csch kh]
//   P = -dE/dh = (eps0 eps_r kappa^2 / 2) [2 psi_p psi_b csch kh coth kh
//                                          - (psi_p^2 + psi_b^2) csch^2 kh]
// using d(coth x)/dx = -csch^2 x and d(csch x)/dx = -csch x coth x.
// Derjaguin: with docs/model.md's p' = -kappa csch kh and q' = kappa (coth kh - 1),
// 2 pi R* E = -pi eps0 eps_r R* [2 psi_p psi_b p' + (psi_p^2 + psi_b^2) q'], force 6.
double double_layer_energy_J_m2(double eps_r, double kappa, double psi_p, double psi_b,
                                double h);
double double_layer_pressure_Pa(double eps_r, double kappa, double psi_p, double psi_b,
                                double h);

// The same pressure with its constants folded once, for surface element integration's
// thousands of evaluations per step (one exponential each).
class DoubleLayer {
 public:
  DoubleLayer(double eps_r, double kappa, double psi_p, double psi_b);
  double pressure_Pa(double h) const;
  // The cross term c0 2 psi_p psi_b csch coth and the squares term -c0 (psi_p^2 + psi_b^2)
  // csch^2 of the pressure; their energies per area go as csch(kappa h) and
  // (1 - coth(kappa h)).
  std::pair<double, double> pressure_terms_Pa(double h) const;
  // Those energies per area (J/m^2): (c0/kappa) 2 psi_p psi_b csch and
  // (c0/kappa)(psi_p^2 + psi_b^2)(1 - coth).
  std::pair<double, double> energy_terms_J_m2(double h) const;

 private:
  double c0_, kappa_, cross_, sum_squares_;  // eps0 eps_r kappa^2 / 2, 2 psi_p psi_b, ...
};

}  // namespace bubbledem::plate
