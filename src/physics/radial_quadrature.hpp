#pragma once
// Internal to the radial rules (radial_rule.hpp): what the flat triangle's, the sphere
// patch's and the cylinder patch's rules share, the gap integral in panels and the signed
// fans' arcs (radial_quadrature.cpp).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>
#include <numbers>

#include "physics/forces.hpp"
#include "physics/gauss_legendre.hpp"

namespace bubbledem::radial {

using Eigen::Vector2d;
using Eigen::Vector3d;

// Points per gap panel and per arc (cylinder patches whose circles are wider than their
// facing strip), and the growth of the gap between panel ends.
constexpr int kPanelPoints = 8, kArcPoints = 4;
constexpr double kPanelGrowth = 8;

// The rule on a panel of unit width: positions t = (1 - cos pi u) / 2 of the Gauss points u
// in [0, 1], and weights (dt/du included). The map absorbs square-root kinks at the ends.
struct PanelRule {
  std::array<double, kPanelPoints> at{}, weight{};
  PanelRule() {
    for (int j = 0; j < kPanelPoints; ++j) {
      double u = 0.5 * (Gauss<kPanelPoints>::x[j] + 1);
      at[j] = 0.5 * (1 - std::cos(std::numbers::pi * u));
      weight[j] = 0.5 * std::numbers::pi * std::sin(std::numbers::pi * u) * 0.5 * Gauss<kPanelPoints>::w[j];
    }
  }
};

struct Angle {
  double a, s, c;  // the angle and its sine and cosine
};

// The fan (F, P, Q) with F at the origin: the wedge of angles [lo, hi] measured from the
// normal of the line PQ, which lies at distance d; sign: +-1 as the fan adds to or takes
// from the triangle, 0 for a fan of no area (F on the line).
struct Fan {
  Vector2d normal, tangent;
  double d = 0, sign = 0;
  Angle lo{0, 0, 1}, hi{0, 0, 1};
};

// The angle of p in the frame (normal, tangent), with its sine and cosine.
Angle angle_of(const Vector2d& p, const Vector2d& normal, const Vector2d& tangent);

// The arcs' signed angle theta and signed integral v of the unit radial vector, the circle
// clipped at c (the cosine of its arcs' limit from the fan's line's normal).
void add_arcs(const Fan& f, double c, double& theta, Vector2d& v);

// The gap integral's panel ends from h_min to h_top, kinks included.
std::vector<double> panel_ends(double h_min, double h_top, std::vector<double> kinks);

// Gauss points of the gap integral from h_min to h_top; `node(h, dh)` adds one. A panel
// [h_a, h_b] takes them in ln h, ln h = ln h_a + t ln(h_b / h_a), where the kernels' powers of
// h are smooth (8 points over a factor 8 of a 1/h^3 kernel with square-root kinks at the ends:
// within 1e-5), or in h where h_a <= 0.
template <class Node>
void gap_integral(double h_min, double h_top, const std::vector<double>& kinks, Node node) {
  static const PanelRule panel;
  std::vector<double> ends = panel_ends(h_min, h_top, kinks);
  for (size_t k = 0; k + 1 < ends.size(); ++k) {
    double ha = ends[k], hb = ends[k + 1];
    if (ha > 0) {
      double span = std::log(hb / ha);
      for (int j = 0; j < kPanelPoints; ++j) {
        double h = ha * std::exp(span * panel.at[j]);
        node(h, h * span * panel.weight[j]);
      }
    } else {
      for (int j = 0; j < kPanelPoints; ++j) node(ha + (hb - ha) * panel.at[j], (hb - ha) * panel.weight[j]);
    }
  }
}

}  // namespace bubbledem::radial
