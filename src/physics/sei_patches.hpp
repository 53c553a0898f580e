#pragma once
// Internal to surface element integration (sei.hpp): the parameter maps of a face triangle,
// an edge cylinder and a vertex sphere, which the subdivision (sei_subdivision.cpp) walks.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "physics/sei_integrator.hpp"

namespace bubbledem::sei {

// A face triangle: the parameter is the body-frame point itself.
struct FacePatch {
  Vector3d n;
  Local at(const Vector3d& q) const { return {q, n}; }
  Vector3d mid(const Vector3d& a, const Vector3d& b) const { return 0.5 * (a + b); }
  Vector3d centroid(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    return (a + b + c) / 3;
  }
  double area(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    return 0.5 * (b - a).cross(c - a).norm();
  }
};

// An edge cylinder: parameter (t in [0, 1] along the edge, phi in [0, Phi] from n1 to n2).
// Developable: the area is L r_e dt dphi.
// The angle enters through tau = tan(phi / 2) (phi < pi on a convex hull), whose normal
// ((1 - tau^2) n1 + 2 tau b) / (1 + tau^2) needs no trigonometry; dphi = 2 dtau / (1 + tau^2)
// is each point's density.
struct EdgePatch {
  Vector3d a, e, n1, b;  // start, edge vector, first normal, unit normal to n1 towards n2
  double r_e, scale;     // scale = L r_e
  static double tau(double phi) { return std::tan(0.5 * phi); }
  Local at(const Vector3d& q) const {
    double t2 = q.y() * q.y(), d = 1 / (1 + t2);
    Vector3d n = ((1 - t2) * d) * n1 + (2 * q.y() * d) * b;
    return {a + q.x() * e + r_e * n, n, 2 * d};
  }
  Vector3d mid(const Vector3d& p, const Vector3d& q) const { return 0.5 * (p + q); }
  Vector3d centroid(const Vector3d& p, const Vector3d& q, const Vector3d& r) const {
    return (p + q + r) / 3;
  }
  double area(const Vector3d& lo, const Vector3d& hi) const {  // of a parameter rectangle
    return scale * std::abs((hi - lo).x() * (hi - lo).y());
  }
};

// A vertex sphere: the parameter is the unit normal; the area is r_e^2 times the solid
// angle (Van Oosterom and Strackee: tan(Omega/2) = |a.(b x c)| / (1 + a.b + b.c + c.a)).
struct VertexPatch {
  Vector3d v;
  double r_e;
  Local at(const Vector3d& u) const { return {v + r_e * u, u}; }
  Vector3d mid(const Vector3d& a, const Vector3d& b) const { return (a + b).normalized(); }
  Vector3d centroid(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    return (a + b + c).normalized();
  }
  double area(const Vector3d& a, const Vector3d& b, const Vector3d& c) const {
    double omega = 2 * std::atan2(std::abs(a.dot(b.cross(c))), 1 + a.dot(b) + b.dot(c) + c.dot(a));
    return r_e * r_e * omega;
  }
};

}  // namespace bubbledem::sei
