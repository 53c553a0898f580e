#pragma once
// The force laws of docs/model.md section 3 as pure functions. Normal forces are signed
// magnitudes along n, the unit normal from the bubble centre towards the particle:
// positive repels, negative attracts. SI units throughout.
#include <numbers>

namespace bubbledem::forces {

constexpr double kVacuumPermittivity_F_m = 8.854e-12;

// [1] F_G = -(4/3) pi R^3 rho_p g, along z (the paper's eq. 1 lacks the pi).
double gravity_z_N(double R, double rho_p, double g);

// [2] F_B = +(1/3) pi R^3 rho_l g (2 + 3 cos a - cos^3 a), along z; alpha = 0 before attachment
// gives the full displaced volume (4/3) pi R^3.
double buoyancy_z_N(double R, double rho_l, double g, double alpha);

// [3] Stokes drag F = -6 pi mu R v (the paper's eq. 3 has a stray rho_p): the coefficient.
double stokes_drag_coefficient_N_s_m(double mu, double R);
// Rotational Stokes drag T = -8 pi mu R^3 omega (not in the paper): the coefficient.
double rotational_drag_coefficient_N_m_s(double mu, double R);

// [4] Taylor lubrication F = -6 pi mu R*^2 v_n (1/h_s - 1/h_L) n while h < h_L: the
// coefficient multiplying -v_n; zero at and beyond h_L. The (1/h - 1/h_L) form makes the
// force vanish continuously at h_L.
double lubrication_coefficient_N_s_m(double mu, double R_star, double h, double h_s, double h_L);

// [5] van der Waals F = -A R* / (6 h_s^2) (sphere-sphere, Derjaguin).
double van_der_waals_N(double A, double R_star, double h_s);

// [6-9] constant-potential HHF double layer: F = -dV/dh =
// -pi eps0 eps_r R* [2 psi_p psi_b p' + (psi_p^2 + psi_b^2) q'], with
// p' = -2 kappa e^{-kh} / (1 - e^{-2kh}), q' = 2 kappa e^{-2kh} / (1 - e^{-2kh}).
// Like-signed potentials repel at large h (the paper's eq. 7 as printed attracts).
double double_layer_N(double eps_r, double R_star, double kappa, double psi_p, double psi_b,
                      double h_s);

// [10] power-law hydrophobic force F = -K R* / (6 h_s^2).
double hydrophobic_N(double K, double R_star, double h_s);

// [14] contact spring F = k delta for overlap delta = -h > 0 (the dashpot -eta v_n is
// applied implicitly, see force_model).
double contact_spring_N(double k, double h);

// [12] capillary force F = -2 pi R sigma sin(a) sin(theta - a) (attracts while a < theta).
double capillary_N(double R, double sigma, double alpha, double theta);
// Its stiffness against the gap: -dF/dh = -2 pi sigma sin(theta - 2a) / sin(a), using
// cos a = 1 - delta'/R and d delta'/dh = -1. Positive near the equilibrium a = theta.
double capillary_stiffness_N_m(double sigma, double alpha, double theta);

// [13] pressure force F = pi R^2 sin^2(a) (2 sigma / R_b - rho_l g H) (the paper's eq. 13 has a
// stray sigma); H: the height of the bubble apex above the centre of the contact line.
double pressure_N(double R, double sigma, double R_b, double rho_l, double g, double H,
                  double alpha);

// docs/model.md section 4: cos a = 1 - delta'/R for the penetration delta' >= 0 into the
// interface sphere of radius R_b + h_crit; clamped to [0, pi].
double central_angle_rad(double delta_prime, double R);

}  // namespace bubbledem::forces
