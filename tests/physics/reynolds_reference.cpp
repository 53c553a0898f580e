// Independent squeeze-film reference: see reynolds_reference.hpp for the equations.
#include "physics/reynolds_reference.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>
#include <numbers>

namespace bubbledem::reynolds_ref {

namespace {


// ---- Gauss-Legendre ----------------------------------------------------------------------

constexpr int kGaussPoints = 16;

struct GaussRule {
  std::array<double, kGaussPoints> x{}, w{};  // nodes and weights on [-1, 1]
};

// Nodes are the roots of P_n (Newton from the Chebyshev guess), w = 2 / ((1 - x^2) P_n'(x)^2).
GaussRule make_gauss_rule() {
  GaussRule g;
  const int n = kGaussPoints;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = x;  // Bonnet: (k + 1) P_{k+1} = (2k + 1) x P_k - k P_{k-1}
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    g.x[i] = x;
    g.w[i] = 2 / ((1 - x * x) * dp * dp);
  }
  return g;
}

template <class F>
double gauss(const GaussRule& g, const F& f, double a, double b) {
  const double c = 0.5 * (a + b), r = 0.5 * (b - a);
  double s = 0;
  for (int i = 0; i < kGaussPoints; ++i) s += g.w[i] * f(c + r * g.x[i]);
  return r * s;
}

// Bisect until the panel and its two halves agree to rel_tol (relative to the finer value).
template <class F>
double adaptive_gauss(const GaussRule& g, const F& f, double a, double b, double coarse,
                      double rel_tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss(g, f, a, m), right = gauss(g, f, m, b), fine = left + right;
  if (depth >= 40 || std::abs(fine - coarse) <= rel_tol * std::abs(fine)) return fine;
  return adaptive_gauss(g, f, a, m, left, rel_tol, depth + 1) +
         adaptive_gauss(g, f, m, b, right, rel_tol, depth + 1);
}

// ---- Graded 1-D grid ---------------------------------------------------------------------

// Faces x_k = half sinh(beta xi_k) / sinh(beta), xi_k = -1 + 2k/n (beta = 0: uniform).
std::vector<double> graded_faces(double half, int n, double beta) {
  std::vector<double> f(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double xi = -1.0 + 2.0 * k / n;
    f[k] = beta > 0 ? half * std::sinh(beta * xi) / std::sinh(beta) : half * xi;
  }
  f[0] = -half;
  f[n] = half;
  return f;
}

}  // namespace

// ---- Closed forms ------------------------------------------------------------------------

double square_plate_constant() {
  // C = 1/12 - (16 / pi^5) sum_{m odd} tanh(m pi / 2) / m^5; terms ~ m^-5, so m < 2001
  // leaves a tail below 1e-14.
  double s = 0;
  for (int m = 1999; m >= 1; m -= 2) s += std::tanh(m * std::numbers::pi / 2) / std::pow(m, 5);
  return 1.0 / 12 - 16 / std::pow(std::numbers::pi, 5) * s;
}

double stefan_square_plate_force(double side_m, double h_m, double mu, double v) {
  return 12 * mu * v * square_plate_constant() * std::pow(side_m, 4) / std::pow(h_m, 3);
}

double stefan_disc_force(double radius_m, double h_m, double mu, double v) {
  return 3 * std::numbers::pi * mu * v * std::pow(radius_m, 4) / (2 * std::pow(h_m, 3));
}

double paraboloid_disc_force(double h0, double R, double rho_max, double mu, double v) {
  // integral_0^rho_max rho^3 / h^3 drho with u = rho^2 / (2R): 2 R^2 integral u / (h0 + u)^3 du
  //   = (R^2 / h0) (1 - h0 / H)^2.
  const double H = h0 + rho_max * rho_max / (2 * R), t = 1 - h0 / H;
  return 6 * std::numbers::pi * mu * v * R * R / h0 * t * t;
}

double squeeze_force_elliptic_paraboloid(double h0, double Rx, double Ry, double mu, double v) {
  // F = A integral dx dy / h^2 with A = 6 mu v / (1/Rx + 1/Ry); x = sqrt(2 Rx) s,
  // y = sqrt(2 Ry) t turn it into 2 sqrt(Rx Ry) integral dA / (h0 + s^2 + t^2)^2 = 2 pi sqrt(Rx Ry) / h0.
  return 12 * std::numbers::pi * mu * v * std::pow(Rx * Ry, 1.5) / ((Rx + Ry) * h0);
}

double cylinder_on_plane_force_per_length(double h0, double r, double mu, double v) {
  // d/dx (h^3 dp/dx) = -12 mu v, p = 6 mu v r / h^2; integral dx / h^2 = pi sqrt(2 r h0) / (2 h0^2).
  return 3 * std::sqrt(2.0) * std::numbers::pi * mu * v * std::pow(r, 1.5) / std::pow(h0, 1.5);
}

double cylinder_on_plane_force_per_length_truncated(double h0, double r, double half_x_m,
                                                    double mu, double v) {
  // integral_{-S}^{S} ds / (1 + s^2)^2 = S / (1 + S^2) + atan S.
  const double w = std::sqrt(2 * r * h0), S = half_x_m / w;
  const double H = h0 + half_x_m * half_x_m / (2 * r);
  const double integral = w / (h0 * h0) * (S / (1 + S * S) + std::atan(S));
  return 6 * mu * v * r * (integral - 2 * half_x_m / (H * H));
}

// ---- Axisymmetric quadrature -------------------------------------------------------------

double squeeze_force_axisymmetric(std::function<double(double)> gap_of_rho, double rho_max,
                                  double mu, double v, double rel_tol) {
  if (!(rho_max > 0)) throw std::invalid_argument("squeeze_force_axisymmetric: rho_max <= 0");
  static const GaussRule g = make_gauss_rule();  // immutable once built
  const auto f = [&](double rho) {
    const double h = gap_of_rho(rho);
    return rho * rho * rho / (h * h * h);
  };
  // Octave panels towards rho = 0, so a minimum gap far narrower than rho_max is still
  // covered by panels of its own size; the innermost [0, rho_max 2^-64] carries ~rho^4.
  constexpr int kOctaves = 64;
  double sum = 0, b = rho_max;
  for (int k = 0; k < kOctaves; ++k) {
    const double a = 0.5 * b;
    sum += adaptive_gauss(g, f, a, b, gauss(g, f, a, b), rel_tol, 0);
    b = a;
  }
  sum += gauss(g, f, 0.0, b);
  return 6 * std::numbers::pi * mu * v * sum;
}

// ---- Finite-volume solver on a rectangle -------------------------------------------------

double squeeze_force_rectangle(std::function<double(double, double)> gap_m, double half_x_m,
                               double half_y_m, double mu, double v, const RectangleGrid& grid) {
  const int nx = grid.nx, ny = grid.ny;
  if (nx < 1 || ny < 1 || !(half_x_m > 0) || !(half_y_m > 0))
    throw std::invalid_argument("squeeze_force_rectangle: bad grid");
  const std::vector<double> xf = graded_faces(half_x_m, nx, grid.grading_x);
  const std::vector<double> yf = graded_faces(half_y_m, ny, grid.grading_y);
  std::vector<double> xc(nx), yc(ny);
  for (int i = 0; i < nx; ++i) xc[i] = 0.5 * (xf[i] + xf[i + 1]);
  for (int j = 0; j < ny; ++j) yc[j] = 0.5 * (yf[j] + yf[j + 1]);
  const auto id = [nx](int i, int j) { return j * nx + i; };
  const auto cube = [](double h) { return h * h * h; };

  // A p = b with A_PP = sum of the face conductances a_f = h_f^3 * length_f / d_f,
  // A_PN = -a_f, b_P = 12 mu v area_P (p = 0 beyond the boundary faces).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(5 * static_cast<std::size_t>(nx) * ny);
  Eigen::VectorXd rhs(nx * ny), area(nx * ny);
  for (int j = 0; j < ny; ++j) {
    const double dy = yf[j + 1] - yf[j];
    for (int i = 0; i < nx; ++i) {
      const double dx = xf[i + 1] - xf[i];
      const int P = id(i, j);
      double diag = 0;
      // East / west faces (x = const, length dy), then north / south (y = const, length dx).
      for (int s : {-1, 1}) {
        const int ni = i + s;
        const double x_face = s > 0 ? xf[i + 1] : xf[i];
        const double d = (ni < 0 || ni >= nx) ? 0.5 * dx : std::abs(xc[ni] - xc[i]);
        const double a = cube(gap_m(x_face, yc[j])) * dy / d;
        diag += a;
        if (ni >= 0 && ni < nx) trip.emplace_back(P, id(ni, j), -a);
      }
      for (int s : {-1, 1}) {
        const int nj = j + s;
        const double y_face = s > 0 ? yf[j + 1] : yf[j];
        const double d = (nj < 0 || nj >= ny) ? 0.5 * dy : std::abs(yc[nj] - yc[j]);
        const double a = cube(gap_m(xc[i], y_face)) * dx / d;
        diag += a;
        if (nj >= 0 && nj < ny) trip.emplace_back(P, id(i, nj), -a);
      }
      trip.emplace_back(P, P, diag);
      area[P] = dx * dy;
      rhs[P] = 12 * mu * v * dx * dy;
    }
  }
  Eigen::SparseMatrix<double> A(nx * ny, nx * ny);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("squeeze_force_rectangle: factorisation failed");
  const Eigen::VectorXd p = ldlt.solve(rhs);
  return p.dot(area);
}

double squeeze_force_rectangle(std::function<double(double, double)> gap_m, double half_x_m,
                               double half_y_m, double mu, double v, int n, double grading) {
  return squeeze_force_rectangle(std::move(gap_m), half_x_m, half_y_m, mu, v,
                                 RectangleGrid{n, n, grading, grading});
}

}  // namespace bubbledem::reynolds_ref
