#pragma once
// The steady axisymmetric Navier-Stokes flow past a sphere (the bubble), computed
// (docs/flow_solver.md, ../shared/MODEL.md section 13, issue 17). Dimensionless as in
// flow_field.hpp: lengths in R_b, velocities in U, psi in U R_b^2, vorticity in U / R_b,
// Re = 2 R_b U / nu, theta from the upstream axis, u_r = -psi_theta / (r^2 sin theta),
// u_theta = psi_r / (r sin theta), omega_phi = E^2 psi / (r sin theta).
//
// Stream function - vorticity on the grid r = exp(xi), xi and theta uniform; second-order
// differences (second-order upwind for the advection of vorticity); Newton's method on the
// coupled discrete system with Eigen's SparseLU, continued in Re from min(Re, 10) in steps of x4 (the LU reused while it converges).
#include <optional>
#include <string>
#include <vector>

namespace bubbledem {

// "immobile": no slip (a rigid sphere, a contaminated bubble); "mobile": zero shear stress
// and no penetration (a clean bubble).
enum class FlowSurface { immobile, mobile };
std::string to_string(FlowSurface surface);
// Throws InputError naming `option`, the value and the allowed names.
FlowSurface parse_flow_surface(const std::string& name, const std::string& option = "surface");

// Reynolds numbers the solver accepts (steady axisymmetric flow).
inline constexpr double kNsMinReynolds = 1.0;
inline constexpr double kNsMaxReynolds = 400.0;
// Bumped whenever the discretisation changes: part of the cache key.
inline constexpr int kNsSolverVersion = 1;

// xi = ln r = ln(r_max) (eta + beta (eta^2 - eta)) with eta uniform in [0, 1]: the spacing in
// xi at the surface is (1 - beta) times the mean, at r_max (1 + beta) times.
struct NsGrid {
  int n_r = 150;       // nodes in eta, the surface and the outer boundary included
  int n_theta = 120;   // nodes in theta, both axes included
  double r_max = 50;   // outer radius, R_b
  double beta = 0.75;  // clustering towards the surface, in [0, 0.9]

  double deta() const { return 1.0 / (n_r - 1); }
  double xi(double eta) const;         // ln r
  double dxi_deta(double eta) const;   // d xi / d eta
  double d2xi_deta2() const;           // d^2 xi / d eta^2 (a constant)
  double eta_of_r(double r) const;     // the inverse, for r in [1, r_max]
};
// Throws InputError when a size is below 20 or above 2000, r_max is not in [5, 1000] or beta
// not in [0, 0.9].
void validate_ns_grid(const NsGrid& grid, const std::string& option = "grid");

struct NsConvergence {
  int newton_iterations = 0;           // in all continuation steps
  int continuation_steps = 0;          // Reynolds numbers solved, the last one included
  double residual_norm = 0;            // max-norm of the discrete residual at the end
  std::vector<double> residual_history;  // after each Newton iteration at the final Re
  double seconds = 0;                  // wall time of the solve
  double cpu_seconds = 0;              // processor time of the solve
};

struct NsSolution {
  double reynolds = 0;
  FlowSurface surface = FlowSurface::immobile;
  NsGrid grid;
  std::vector<double> psi, omega;  // node (i, j) at i * n_theta + j; r_i = exp(xi(i deta))
  NsConvergence convergence;

  double dtheta() const;
  double r(int i) const;
  double theta(int j) const;
  double psi_at(int i, int j) const { return psi[std::size_t(i) * grid.n_theta + j]; }
  double omega_at(int i, int j) const { return omega[std::size_t(i) * grid.n_theta + j]; }
};

// Throws InputError naming `option` when Re is outside [kNsMinReynolds, kNsMaxReynolds].
void validate_ns_reynolds(double reynolds, const std::string& option = "reynolds");

// Throws InputError for Re outside [kNsMinReynolds, kNsMaxReynolds] or a bad grid, and
// SimulationError when Newton's method does not converge.
NsSolution solve_navier_stokes(double reynolds, FlowSurface surface, const NsGrid& grid = {});

struct FlowFigures {
  double drag_coefficient = 0;           // F / (1/2 rho U^2 pi R_b^2)
  double pressure_drag_coefficient = 0;  // the part of the surface pressure
  double viscous_drag_coefficient = 0;   // the part of the viscous stresses
  // Immobile: where the surface vorticity changes sign; mobile: where the surface velocity
  // reverses. Degrees from the front stagnation point; none when the flow stays attached.
  std::optional<double> separation_angle_deg;
  double wake_length_radii = 0;  // recirculation behind the rear surface along the axis, R_b
};
FlowFigures flow_figures(const NsSolution& solution);

}  // namespace bubbledem
