// Newton's method on the discrete Navier-Stokes system (ns_system.hpp) with Eigen's SparseLU,
// a backtracking line search, and continuation in Re from Re <= 5 (docs/flow_solver.md).
#include <Eigen/SparseLU>
#include <chrono>
#include <ctime>
#include <cmath>
#include <sstream>
#include <spdlog/spdlog.h>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/navier_stokes.hpp"
#include "physics/flow/ns_system.hpp"

namespace bubbledem {

std::string to_string(FlowSurface surface) {
  return surface == FlowSurface::immobile ? "immobile" : "mobile";
}

FlowSurface parse_flow_surface(const std::string& name, const std::string& option) {
  if (name == "immobile") return FlowSurface::immobile;
  if (name == "mobile") return FlowSurface::mobile;
  throw InputError(option + ": unknown surface \"" + name +
                   "\" (allowed: immobile (no slip), mobile (zero shear stress))");
}

void validate_ns_grid(const NsGrid& grid, const std::string& option) {
  auto bad = [&](const std::string& what) {
    std::ostringstream s;
    s << option << ": " << grid.n_r << "x" << grid.n_theta << " with r_max " << grid.r_max
      << ": " << what;
    throw InputError(s.str());
  };
  if (grid.n_r < 20 || grid.n_r > 2000 || grid.n_theta < 20 || grid.n_theta > 2000)
    bad("n_r and n_theta must be integers in [20, 2000]");
  if (!(grid.r_max >= 5 && grid.r_max <= 1000)) bad("r_max must be in [5, 1000] radii");
  if (!(grid.beta >= 0 && grid.beta <= 0.9)) bad("beta (clustering) must be in [0, 0.9]");
}

void validate_ns_reynolds(double reynolds, const std::string& option) {
  if (reynolds >= kNsMinReynolds && reynolds <= kNsMaxReynolds) return;
  std::ostringstream s;
  s << option << ": Reynolds number " << reynolds << " is outside [" << kNsMinReynolds << ", "
    << kNsMaxReynolds << "] (the steady axisymmetric flow the solver computes)";
  throw InputError(s.str());
}

double NsGrid::xi(double eta) const { return std::log(r_max) * (eta + beta * (eta * eta - eta)); }
double NsGrid::dxi_deta(double eta) const { return std::log(r_max) * (1 + beta * (2 * eta - 1)); }
double NsGrid::d2xi_deta2() const { return 2 * beta * std::log(r_max); }
double NsGrid::eta_of_r(double r) const {
  const double q = std::log(r) / std::log(r_max);  // (1 - beta) eta + beta eta^2 = q
  if (beta < 1e-12) return q;
  return (-(1 - beta) + std::sqrt((1 - beta) * (1 - beta) + 4 * beta * q)) / (2 * beta);
}

double NsSolution::dtheta() const { return M_PI / (grid.n_theta - 1); }
double NsSolution::r(int i) const { return std::exp(grid.xi(i * grid.deta())); }
double NsSolution::theta(int j) const { return j * dtheta(); }

namespace {

using flow::NsProblem;

struct NewtonResult {
  int iterations = 0;
  double residual = 0;
  std::vector<double> history;
};

double max_norm(const Eigen::VectorXd& v) { return v.lpNorm<Eigen::Infinity>(); }

// Newton iterations until the max-norm of the residual is below `tol`. The LU of the last
// Jacobian is reused (a chord step) while that cuts the residual at least tenfold; a fresh
// Jacobian's step is backtracked until the residual falls. Throws when the linear solve fails
// or the residual stops falling.
NewtonResult newton(const NsProblem& p, Eigen::VectorXd& x, double tol, int max_iter) {
  NewtonResult out;
  Eigen::VectorXd f, trial_f;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> jac(x.size(), x.size());
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  flow::assemble_ns(p, x, f, nullptr);
  double norm = max_norm(f);
  bool have_lu = false, fresh = false;
  for (int it = 0; it < max_iter && norm > tol; ++it) {
    if (!have_lu) {
      flow::assemble_ns(p, x, f, &triplets);
      jac.setFromTriplets(triplets.begin(), triplets.end());
      lu.compute(jac);
      if (lu.info() != Eigen::Success)
        throw SimulationError("Navier-Stokes: the sparse LU of the Jacobian failed at Re " +
                              std::to_string(p.reynolds) + ": " + lu.lastErrorMessage());
      have_lu = fresh = true;
    }
    const Eigen::VectorXd dx = lu.solve(-f);
    double step = 1;
    for (;; step *= 0.5) {
      flow::assemble_ns(p, x + step * dx, trial_f, nullptr);
      const double t = max_norm(trial_f);
      if (!fresh || t < norm || step < 1.0 / 64) break;
    }
    if (!fresh && !(max_norm(trial_f) < norm / 10)) {  // the stale LU no longer helps
      have_lu = false;
      continue;
    }
    x += step * dx;
    f = trial_f;
    norm = max_norm(f);
    out.history.push_back(norm);
    ++out.iterations;
    fresh = false;
    if (!std::isfinite(norm)) break;
  }
  out.residual = norm;
  if (!(norm <= tol))
    throw SimulationError("Navier-Stokes: Newton's method did not converge at Re " +
                          std::to_string(p.reynolds) + " (residual " + std::to_string(norm) +
                          " after " + std::to_string(out.iterations) + " iterations)");
  return out;
}

// Reynolds numbers of the continuation: Re0 = min(Re, 10), then x4 steps to Re.
std::vector<double> continuation_path(double re) {
  std::vector<double> path;
  for (double r = std::min(re, 10.0); r < re; r *= 4) path.push_back(r);
  path.push_back(re);
  return path;
}

}  // namespace

NsSolution solve_navier_stokes(double reynolds, FlowSurface surface, const NsGrid& grid) {
  validate_ns_reynolds(reynolds);
  validate_ns_grid(grid);
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  NsProblem p{reynolds, surface, grid};
  Eigen::VectorXd x = flow::creeping_flow_guess(p);
  NsSolution sol;
  const auto path = continuation_path(reynolds);
  for (std::size_t k = 0; k < path.size(); ++k) {
    p.reynolds = path[k];
    const bool last = k + 1 == path.size();
    const NewtonResult nr = newton(p, x, last ? 1e-9 : 1e-3, 40);
    sol.convergence.newton_iterations += nr.iterations;
    if (last) sol.convergence.residual_history = nr.history, sol.convergence.residual_norm = nr.residual;
    spdlog::debug("navier-stokes Re {}: {} Newton iterations, residual {:.3g}", p.reynolds,
                  nr.iterations, nr.residual);
  }
  sol.reynolds = reynolds;
  sol.surface = surface;
  sol.grid = grid;
  sol.convergence.continuation_steps = int(path.size());
  const std::size_t n = std::size_t(grid.n_r) * grid.n_theta;
  sol.psi.resize(n);
  sol.omega.resize(n);
  for (std::size_t m = 0; m < n; ++m) sol.psi[m] = x[2 * m], sol.omega[m] = x[2 * m + 1];
  sol.convergence.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sol.convergence.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return sol;
}

}  // namespace bubbledem
