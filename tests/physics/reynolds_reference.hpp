#pragma once
// Independent numerical reference for squeeze-film lubrication (test support only).
//
// Reynolds' thin-film equation for two rigid no-slip surfaces approaching at normal speed v
// (v > 0: the gap closes, dh/dt = -v), with viscosity mu and local gap h(x, y) > 0:
//
//     div( h^3 grad p ) = -12 mu v   in the film region Omega,   p = 0 on its boundary,
//
// and the (repulsive, positive) force is F = integral_Omega p dA. Everything is SI: m, Pa s,
// m/s, N (N/m for the per-length cylinder law). A sphere-like contact is often written as
// F = 6 pi mu v R_eff^2 / h0 with h0 the minimum gap.
//
// Nothing here is shared with the code under test: a finite-volume solver on a rectangle,
// an adaptive quadrature of the exact axisymmetric solution, and closed forms.
#include <functional>

namespace bubbledem::reynolds_ref {

// ---- Closed forms ------------------------------------------------------------------------

// C = integral over the unit square of psi, lap psi = -1, psi = 0 on the edges:
//   psi = sum_{m, n odd} 16 sin(m pi x) sin(n pi y) / (pi^4 m n (m^2 + n^2)), so
//   C = (64 / pi^6) sum_{m, n odd} 1 / (m^2 n^2 (m^2 + n^2)) = 0.0351442537...
// Summing n with sum_{n odd} 1 / (n^2 + m^2) = pi tanh(m pi / 2) / (4 m) leaves the
// fast single series used here: C = 1/12 - (16 / pi^5) sum_{m odd} tanh(m pi / 2) / m^5.
double square_plate_constant();

// Stefan's square plate of side L at constant gap h: F = 12 mu v C L^4 / h^3.
double stefan_square_plate_force(double side_m, double h_m, double mu, double v);

// Stefan's disc of radius a at constant gap h: F = 3 pi mu v a^4 / (2 h^3).
double stefan_disc_force(double radius_m, double h_m, double mu, double v);

// Paraboloid h = h0 + rho^2 / (2 R) on the disc rho <= rho_max (p = 0 there):
//   F = 6 pi mu v (R^2 / h0) (1 - h0 / H)^2,  H = h(rho_max);  rho_max -> inf: 6 pi mu v R^2 / h0.
double paraboloid_disc_force(double h0, double R, double rho_max, double mu, double v);

// Elliptic paraboloid h = h0 + x^2 / (2 Rx) + y^2 / (2 Ry) on the infinite plane.
// p = 6 mu v / ((1/Rx + 1/Ry) h^2) solves the equation exactly (h^3 grad p = -2 A grad h and
// lap h = 1/Rx + 1/Ry), so F = 12 pi mu v (Rx Ry)^(3/2) / ((Rx + Ry) h0);
// Rx = Ry = R gives 6 pi mu v R^2 / h0.
double squeeze_force_elliptic_paraboloid(double h0, double Rx, double Ry, double mu, double v);

// Infinitely long cylinder of radius r parallel to a plane, h = h0 + x^2 / (2 r):
// p(x) = 6 mu v r / h(x)^2, so F / L = 3 sqrt(2) pi mu v r^(3/2) / h0^(3/2)   [N/m].
double cylinder_on_plane_force_per_length(double h0, double r, double mu, double v);

// The same strip cut at |x| <= half_x with p(+-half_x) = 0: p = 6 mu v r (1/h^2 - 1/H^2),
// H = h(half_x); with s = x / sqrt(2 r h0), S = half_x / sqrt(2 r h0):
//   F / L = 6 mu v r [ sqrt(2 r h0) / h0^2 (S / (1 + S^2) + atan S) - 2 half_x / H^2 ].
double cylinder_on_plane_force_per_length_truncated(double h0, double r, double half_x_m,
                                                    double mu, double v);

// ---- Axisymmetric quadrature -------------------------------------------------------------

// Any axisymmetric gap h(rho) > 0 on the disc rho <= rho_max, p(rho_max) = 0. Integrating
// (1/rho) d/drho (rho h^3 dp/drho) = -12 mu v once gives dp/drho = -6 mu v rho / h^3, and by
// parts F = 2 pi integral p rho drho = 6 pi mu v integral_0^rho_max rho^3 / h^3 drho.
// The integral is taken over 64 octave panels [rho_max 2^-(k+1), rho_max 2^-k] (plus
// [0, rho_max 2^-64]), each refined by bisection with 16-point Gauss-Legendre until the panel
// and its two halves agree to rel_tol. The integrand is positive, so the relative error of F
// is bounded by about rel_tol; measured against closed forms (paraboloid and exact sphere,
// h0 = 1 nm ... 100 um, R = 2 um ... 5 mm, rho_max = 3 ... 1e6 film widths sqrt(2 R h0); flat
// disc; a step gap) it is below 2e-14, in ~15 us per call.
double squeeze_force_axisymmetric(std::function<double(double)> gap_of_rho, double rho_max,
                                  double mu, double v, double rel_tol = 1e-10);

// ---- Finite-volume solver on a rectangle -------------------------------------------------

// Cell-centred grid on [-half_x, half_x] x [-half_y, half_y]. Cell faces in each direction
// sit at x = half_x sinh(beta xi) / sinh(beta), xi uniform in [-1, 1]: beta = 0 is uniform,
// beta > 0 packs cells towards the centre (centre cell / edge cell ~ 1 / cosh(beta)).
struct RectangleGrid {
  int nx = 100, ny = 100;
  double grading_x = 0.0, grading_y = 0.0;  // beta per direction
};

// Each cell balances the face fluxes h_f^3 (p_nb - p_P) / d * (face length) against
// 12 mu v * (cell area): h_f is the gap at the face midpoint, d the distance between the
// centres, or from the centre to the boundary face (p = 0 there, half a cell) on the edges.
// The system is symmetric positive definite (Eigen::SimplicialLDLT); F = sum p_P * area_P.
// Second-order: Stefan's square plate is met to +2.4e-3 at n = 40 and +6.0e-4 at n = 80 (uniform),
// the error falling 4x per doubling of n. A sharp minimum at the centre wants beta ~ 2-3.
double squeeze_force_rectangle(std::function<double(double, double)> gap_m, double half_x_m,
                               double half_y_m, double mu, double v, const RectangleGrid& grid);

// n x n cells with the same grading beta in both directions.
double squeeze_force_rectangle(std::function<double(double, double)> gap_m, double half_x_m,
                               double half_y_m, double mu, double v, int n, double grading = 0.0);

}  // namespace bubbledem::reynolds_ref
