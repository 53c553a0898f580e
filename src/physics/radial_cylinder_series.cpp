// The cylinder patch's angular sums over the arcs of a circle (radial_cylinder.hpp): by the
// series in x = eta^2 / (4 r_e q) with the arcs' integrals in closed form, or by
// Gauss-Legendre points in y = sin chi where the series would lose precision.
#include <algorithm>
#include <cmath>

#include "physics/radial_cylinder.hpp"

namespace bubbledem::radial {
namespace {

const SeriesTables& series_tables() {
  static const SeriesTables tables;
  return tables;
}

int series_terms(double x_max) {
  const SeriesTables& t = series_tables();
  int K = 0;
  for (double power = 1; K + 1 < SeriesTables::kTerms && t.coef[K] * power > 1e-6 * (1 - x_max);)
    ++K, power *= x_max;
  return K;
}

}  // namespace

Series make_series(const CylinderFrame& f) {
  const auto& c = series_tables().coef;
  Series sr;
  sr.K = series_terms(f.x_top);
  for (int k = 0; k <= sr.K + 2; ++k) {
    sr.a[k] = (k <= sr.K ? (f.q - f.r_e) * c[k] : 0) - (k >= 1 && k - 1 <= sr.K ? 2 * f.q * c[k - 1] : 0);
    sr.d[k] = (f.r_e - f.q) * sr.a[k] - (k >= 1 ? 2 * f.r_e * sr.a[k - 1] : 0);
  }
  return sr;
}

// The sums by the series: the integrals of x^k over the arcs, b^k M_k (x = b sin^2 chi,
// b = rho^2 / (4 r_e q)), from M_k = ((2k - 1) M_(k-1) - [sin^(2k-1) chi cos chi]) / 2k,
// and of x^k sigma, rho b^k [sin^(2k+1) chi / (2k + 1)]; stable for b <= 1 (the recurrence
// multiplies rounding errors by under b per order). Up to the order x^(K+2) that x_max =
// min(b, x_top) needs.
ArcSums series_sums(const CylinderFrame& f, const Series& sr, const ArcEnds& ends, double rho) {
  const SeriesTables& t = series_tables();
  const double b = rho * rho / (4 * f.r_e * f.q);
  const int K = std::min(sr.K, series_terms(std::min(b, f.x_top)));
  std::array<double, 12> p, wc, s2;  // per end: w sin^(2k+1) chi, cos chi, sin^2 chi
  for (int e = 0; e < ends.n; ++e)
    p[e] = ends.w[e] * ends.s[e], wc[e] = ends.c[e], s2[e] = ends.s[e] * ends.s[e];
  double M = ends.chi, bk = 1;  // M_k, b^k
  double g = 0, g_sigma = 0, g_u = 0;
  for (int k = 0; k <= K + 2; ++k) {
    double N = 0, B = 0;  // [w sin^(2k+1) chi] and [w sin^(2k+1) chi cos chi]
    for (int e = 0; e < ends.n; ++e) {
      N += p[e];
      B += p[e] * wc[e];
      p[e] *= s2[e];
    }
    g += sr.a[k] * bk * M;
    g_sigma += sr.a[k] * bk * N * t.inverse_odd[k];
    g_u += sr.d[k] * bk * M;
    M = t.ratio[k] * M - t.inverse_even[k] * B;  // M_(k+1) = ((2k + 1) M_k - B) / (2k + 2)
    bk *= b;
  }
  const double g0 = std::sqrt(f.r_e / f.q);
  ArcSums out;
  out.g = g0 * g, out.g_sigma = g0 * rho * g_sigma, out.g_u = g0 * g_u;
  return out;
}

// The same for b > 1: then every arc keeps sin^2 chi < x_top / b < 1/2, so it lies where
// cos chi keeps its sign, and in y = sin chi (dchi = dy / cos chi) the integrand is smooth:
// 8 Gauss-Legendre points in y per arc, with G exact.
ArcSums y_gauss_sums(const CylinderFrame& f, const Arcs& arcs, double rho) {
  ArcSums out;
  const double q = f.q, r_e = f.r_e, g0 = std::sqrt(r_e / q), b = rho * rho / (4 * r_e * q);
  for (int i = 0; i < arcs.n; ++i) {
    const Arc& a = arcs.arc[i];
    const double side = a.lo.c + a.hi.c > 0 ? 1 : -1;  // the sign of cos chi on the arc
    const double mid = 0.5 * (a.hi.s + a.lo.s), half = 0.5 * (a.hi.s - a.lo.s);
    for (int j = 0; j < kArcPoints; ++j) {
      double w = Gauss<kArcPoints>::w[j];
      double y = mid + half * Gauss<kArcPoints>::x[j], cos_chi = side * std::sqrt(1 - y * y);
      double x = b * y * y, G = g0 * (q - r_e - 2 * q * x) / std::sqrt(1 - x);
      double weight = half * w / cos_chi;  // dchi = dy / cos chi
      out.g += weight * G;
      out.g_sigma += weight * G * rho * cos_chi;
      out.g_u += weight * G * (r_e - q - 2 * r_e * x);
    }
  }
  return out;
}

}  // namespace bubbledem::radial
