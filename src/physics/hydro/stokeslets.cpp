// The regularized Stokeslet resistance solver (bubbledem/physics/stokeslet_resistance.hpp):
// the dense 3N x 3N system, one factorisation, six rigid-body solves.
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <chrono>
#include <cmath>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/stokeslet_resistance.hpp"
#include "physics/hydro/stokeslet_kernels.hpp"

namespace bubbledem {
namespace {

void check(const SurfaceQuadrature& q, double mu, double factor, const std::optional<PlaneWall>& wall) {
  if (q.points.empty() || q.points.size() != q.weights.size())
    throw InputError(fmt::format("Stokeslet solver: {} points and {} weights: need as many of each, at "
                                 "least one", q.points.size(), q.weights.size()));
  if (!(factor > 0) || !(mu > 0))
    throw InputError(fmt::format("Stokeslet solver: the regularisation factor ({:g}) and the viscosity "
                                 "({:g} Pa s) must be positive", factor, mu));
  if (!wall) return;
  for (const auto& x : q.points)
    if (!(x.z() > wall->height))
      throw InputError(fmt::format("Stokeslet solver: a surface point at z = {:g} m is not above the "
                                   "wall at z = {:g} m", x.z(), wall->height));
}

// A (3N x 3N): velocity at point i = sum_j A_ij g_j, the kernel over 8 pi mu, with the pair's
// eps_ij^2 = (eps_i^2 + eps_j^2) / 2 and eps_i^2 = factor^2 w_i.
Eigen::MatrixXd system_matrix(const SurfaceQuadrature& q, double mu, double factor,
                              const std::optional<PlaneWall>& wall) {
  const int n = static_cast<int>(q.points.size());
  const Eigen::Vector3d shift(0, 0, wall ? wall->height : 0);
  Eigen::MatrixXd a(3 * n, 3 * n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d y = q.points[j] - shift;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d x = q.points[i] - shift;
      const double eps = factor * std::sqrt((q.weights[i] + q.weights[j]) / 2);
      a.block<3, 3>(3 * i, 3 * j) =
          wall ? hydro::regularized_blakelet(x, y, eps) : hydro::regularized_stokeslet(x, y, eps);
    }
  }
  return a / (8 * M_PI * mu);
}

// Q (3N x 6): column c the velocity of the unit rigid motion c at every point, U + Omega x r.
Eigen::MatrixXd rigid_motions(const SurfaceQuadrature& q, const Eigen::Vector3d& centre) {
  const int n = static_cast<int>(q.points.size());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(3 * n, 6);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r = q.points[i] - centre;
    m.block<3, 3>(3 * i, 0).setIdentity();
    Eigen::Matrix3d cross;  // Omega x r = -[r]x Omega
    cross << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
    m.block<3, 3>(3 * i, 3) = cross;
  }
  return m;
}

}  // namespace

StokesletSolve stokeslet_resistance(const SurfaceQuadrature& q, const Eigen::Vector3d& centre, double mu,
                                    double factor, std::optional<PlaneWall> wall) {
  check(q, mu, factor, wall);
  const auto start = std::chrono::steady_clock::now();
  const Eigen::MatrixXd q6 = rigid_motions(q, centre);
  Eigen::MatrixXd a = system_matrix(q, mu, factor, wall);
  StokesletSolve s;
  Eigen::MatrixXd g;  // the point forces of the six unit motions
  {
    const Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a);  // in place: a is consumed
    if (llt.info() == Eigen::Success) {
      g = llt.solve(q6);
      s.factorisation = "Cholesky (LLT)";
    } else {
      a = system_matrix(q, mu, factor, wall);  // not positive definite to round-off: LU instead
    }
  }
  if (g.size() == 0) {
    g = Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXd>>(a).solve(q6);
    s.factorisation = "LU (partial pivoting)";
  }
  s.matrix = q6.transpose() * g;  // (F, T) = -Q^T g = -R (U, Omega)
  s.points = static_cast<int>(q.points.size());
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

}  // namespace bubbledem
