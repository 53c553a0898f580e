#pragma once
// Internal to the cylinder patch's radial rule (radial_cylinder.cpp): the patch's frame and
// rectangle in the plane (sigma, eta), the arcs of a circle inside it, and the angular sums
// over those arcs (radial_cylinder_series.cpp).
#include <array>

#include "physics/radial_quadrature.hpp"

namespace bubbledem::radial {

// A cylinder patch's frame about the bubble centre o, and its rectangle in the plane
// (sigma, eta) (radial_rule.hpp).
struct CylinderFrame {
  Vector3d e, u0, v0;       // the axis, the direction towards o and e x u0's sense of psi
  double q = 0, r_e = 0;    // the axis's distance from o; the radius
  double sigma0 = 0, sigma1 = 0, eta0 = 0, eta1 = 0;
  double x_top = 0;         // the largest x = eta^2 / (4 r_e q) in the rectangle
  bool facing = false;
};

// The angular integrals at one radius rho of the (sigma, eta) plane, over the arcs there:
// of G, G sigma, G (r_e cos psi - q) and G r_e sin psi (radial_rule.hpp).
struct ArcSums {
  double g = 0, g_sigma = 0, g_u = 0, g_v = 0;
};

// Arcs of a circle, their ends' angles increasing (hi.a - lo.a <= 2 pi).
struct Arc {
  Angle lo, hi;
};
struct Arcs {
  std::array<Arc, 6> arc;  // a circle in a rectangle: 4 at most, and one cut at chi = 0
  int n = 0;
};

// The arcs' ends as signed (+ upper, - lower) sines and cosines of chi.
struct ArcEnds {
  std::array<double, 12> w, s, c;
  int n = 0;
  double chi = 0;  // the arcs' total angle
};

// The series' constant factors: c_k = c_(k-1) (2k - 1) / 2k of (1 - x)^(-1/2) = sum c_k x^k,
// 1 / (2k + 1), (2k + 1) / (2k + 2) and 1 / (2k + 2).
struct SeriesTables {
  static constexpr int kTerms = 64;
  std::array<double, kTerms + 3> coef, inverse_odd, ratio, inverse_even;
  SeriesTables() {
    for (int k = 0; k < kTerms + 3; ++k) {
      coef[k] = k == 0 ? 1 : coef[k - 1] * (2 * k - 1) / (2 * k);
      inverse_odd[k] = 1.0 / (2 * k + 1);
      ratio[k] = (2.0 * k + 1) / (2 * k + 2);
      inverse_even[k] = 1.0 / (2 * k + 2);
    }
  }
};

// G / sqrt(r_e / q) = ((q - r_e) - 2 q x) (1 - x)^(-1/2) = sum a_k x^k, and G (r_e cos psi -
// q) / sqrt(r_e / q) = sum d_k x^k, d_k = (r_e - q) a_k - 2 r_e a_(k-1), for a patch's q
// and r_e, with (1 - x)^(-1/2) = sum c_k x^k cut where c_k x_top^k < 1e-6 (1 - x_top):
// the terms beyond sum to under 1e-6 of the first.
struct Series {
  int K = 0;
  std::array<double, SeriesTables::kTerms + 3> a, d;
};

// The series for a patch's frame (radial_cylinder_series.cpp).
Series make_series(const CylinderFrame& f);

// The angular sums at radius rho by the series, for b = rho^2 / (4 r_e q) <= 1
// (radial_cylinder_series.cpp).
ArcSums series_sums(const CylinderFrame& f, const Series& sr, const ArcEnds& ends, double rho);

// The same by Gauss-Legendre points over the arcs, for b > 1 (radial_cylinder_series.cpp).
ArcSums y_gauss_sums(const CylinderFrame& f, const Arcs& arcs, double rho);

}  // namespace bubbledem::radial
