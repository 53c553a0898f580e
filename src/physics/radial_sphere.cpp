// The sphere patch's radial rule (radial_rule.hpp), a rounded vertex: its cone as signed
// spherical fans about the direction towards the bubble centre, and its nodes.
#include "physics/radial_rule.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>
#include <numbers>

#include "physics/radial_quadrature.hpp"

namespace bubbledem {

using namespace radial;  // the rules' shared pieces (radial_quadrature.hpp)

namespace {

// The spherical fan (u0, P, Q) on the unit sphere about u0 (basis e1, e2 of the plane
// normal to it): the great circle through P and Q at angular distance delta from u0, d =
// tan(delta), its nearest point's azimuth as the normal; the wedge from P's azimuth to Q's.
Fan make_sphere_fan(const Vector3d& u0, const Vector3d& e1, const Vector3d& e2, const Vector3d& P,
                    const Vector3d& Q, double orientation) {
  Fan f;
  Vector3d N = P.cross(Q);
  double len = N.norm();
  if (len < 1e-15) return f;
  N /= len;
  double s = u0.dot(N);
  Vector3d q = u0 - s * N;  // towards the great circle's point nearest u0
  double qn = q.norm();
  f.d = qn > 1e-300 ? std::abs(s) / qn : 1e300;
  if (f.d <= 1e-12) return f;  // u0 on the great circle: no area
  Vector2d nq(q.dot(e1), q.dot(e2));
  f.normal = nq.norm() > 0 ? nq.normalized() : Vector2d(1, 0);
  f.tangent = Vector2d(-f.normal.y(), f.normal.x());
  f.sign = (s > 0 ? 1 : -1) * orientation;
  f.lo = angle_of(Vector2d(P.dot(e1), P.dot(e2)), f.normal, f.tangent);
  f.hi = angle_of(Vector2d(Q.dot(e1), Q.dot(e2)), f.normal, f.tangent);
  double span = f.hi.a - f.lo.a;
  if (span > std::numbers::pi) span -= 2 * std::numbers::pi;
  if (span <= -std::numbers::pi) span += 2 * std::numbers::pi;
  if (span < 0) std::swap(f.lo, f.hi), span = -span;
  f.hi.a = f.lo.a + span;  // may pass pi: the wedge is contiguous
  return f;
}

double angle_between(const Vector3d& a, const Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// A sphere patch's cone about u0: its signed spherical fans, the gaps where Theta kinks (the
// caller's breaks, the gaps of the fans' great circles and of the corners), and its nearest
// and farthest polar angle from u0.
struct SphereCone {
  std::vector<Fan> fans;
  std::vector<double> kinks;
  double psi_min = std::numbers::pi, psi_max = 0;
};

// From the cone's normals C (in order around it); gap(psi) is the gap at polar angle psi.
template <class Gap>
SphereCone sphere_cone(const std::vector<Vector3d>& C, const Vector3d& u0, const Vector3d& e1,
                       const Vector3d& e2, const std::vector<double>& breaks, Gap gap) {
  const size_t n = C.size();
  Vector3d axis = Vector3d::Zero(), turn = Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) axis += C[i], turn += C[i].cross(C[(i + 1) % n]);
  double orientation = turn.dot(axis) > 0 ? 1 : -1;
  std::vector<Fan> fans;
  std::vector<double> kinks = breaks;
  bool inside = true;
  double psi_min = std::numbers::pi, psi_max = 0;
  for (size_t i = 0; i < n; ++i) {
    const Vector3d &P = C[i], &Q = C[(i + 1) % n];
    Fan f = make_sphere_fan(u0, e1, e2, P, Q, orientation);
    if (u0.dot(P.cross(Q)) * orientation < 0) inside = false;
    double to_P = angle_between(u0, P);
    psi_max = std::max(psi_max, to_P);
    // The arc's nearest point to u0: the great circle's, if it lies on the arc.
    Vector3d N = P.cross(Q).normalized(), q = (u0 - u0.dot(N) * N).normalized();
    bool on_arc = P.cross(q).dot(N) >= 0 && q.cross(Q).dot(N) >= 0;
    psi_min = std::min({psi_min, to_P, on_arc ? angle_between(u0, q) : std::numbers::pi});
    if (f.sign != 0) kinks.push_back(gap(std::atan(f.d)));
    kinks.push_back(gap(to_P));
    fans.push_back(f);
  }
  if (inside) psi_min = 0;
  return {std::move(fans), std::move(kinks), psi_min, psi_max};
}

}  // namespace

bool sphere_patch_nodes(const SpherePatch& s, const Vector3d& o, double R_b, double h_max,
                        const std::vector<double>& breaks, std::vector<GapNode>& out) {
  const Vector3d to_o = o - s.centre;
  const double D = to_o.norm(), r_e = s.radius;
  const Vector3d u0 = to_o / D, e1 = u0.unitOrthogonal(), e2 = u0.cross(e1);
  const double h_near = D - r_e - R_b;  // at psi = 0, the normal towards o
  // 1 - cos psi at gap h, and the gap at polar angle psi, without cancellation:
  // r^2 = (D - r_e)^2 + 2 r_e D (1 - cos psi).
  auto one_minus_cos = [&](double h) { return (h - h_near) * (R_b + h + D - r_e) / (2 * r_e * D); };
  auto gap = [&](double psi) {
    double omc = 2 * std::pow(std::sin(0.5 * psi), 2);
    double r = std::sqrt((D - r_e) * (D - r_e) + 2 * r_e * D * omc);
    return h_near + 2 * r_e * D * omc / (r + D - r_e);
  };
  const auto& C = s.cone;
  const size_t n = C.size();
  if (n < 3) return false;
  const SphereCone cone = sphere_cone(C, u0, e1, e2, breaks, gap);
  double h_min = gap(cone.psi_min),
         h_top = std::min({gap(cone.psi_max), h_max, gap(std::acos(r_e / D))});
  if (h_top <= h_min) return true;
  gap_integral(h_min, h_top, cone.kinks, [&](double h, double dh) {
    double omc = std::max(0.0, one_minus_cos(h)), cos_psi = 1 - omc;
    double sin_psi = std::sqrt(std::max(0.0, omc * (2 - omc)));
    double facing = D * cos_psi - r_e;  // r times the facing weight w
    if (facing <= 0) return;
    double theta = 0;
    Vector2d v = Vector2d::Zero();
    for (const Fan& f : cone.fans)
      if (f.sign != 0) add_arcs(f, sin_psi > 0 ? f.d * cos_psi / sin_psi : 1, theta, v);
    if (theta <= 0) return;
    double r = R_b + h, f = dh * (r_e / D) * facing;
    GapNode node;
    node.h_m = h;
    node.scalar_m2 = f * theta;
    node.vector_m2 = (f / r) * ((r_e * cos_psi - D) * theta * u0 + r_e * sin_psi * (v.x() * e1 + v.y() * e2));
    out.push_back(node);
  });
  return true;
}

}  // namespace bubbledem
