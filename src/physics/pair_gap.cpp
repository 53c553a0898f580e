// The particle-particle gap (pair_gap.hpp, docs/swarm.md): analytic for two spheres, else
// Bullet's GJK (EPA in overlap) between the Models' collision shapes, certified as the
// particle-bubble gap is (gap.hpp, gap.cpp).
#include "bubbledem/physics/pair_gap.hpp"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/closest_point.hpp"
#include "physics/gap_query.hpp"

namespace bubbledem {

struct PairGapQuery::Impl {
  btVector3 axis{1, 0, 0};  // GJK's last separating axis: the next query's first guess
  long fallbacks = 0;
};

namespace {

constexpr double kCertifiedTo_m = 1e-11;  // 0.01 nm, as the particle-bubble gap

Eigen::Vector3d origin_of(const btTransform& pose) {
  const btVector3& o = pose.getOrigin();
  return {o.x(), o.y(), o.z()};
}

Eigen::Vector3d eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

// The radius GJK rounds a shape's core by: a sphere is its centre and a margin R; a hull its
// polyhedron and the Model's margin (0, or r_e under the surface film model).
double margin_of(const Model& m) {
  return m.shape->is_sphere ? m.shape->equivalent_radius_m : m.collision_margin_m;
}

// max over the core of n.x (the support function), n in the world frame.
double core_support(const Model& m, const btTransform& pose, const Eigen::Vector3d& n) {
  double at_origin = n.dot(origin_of(pose));
  if (m.shape->is_sphere) return at_origin;
  Eigen::Vector3d n_body = rotation_of(pose).transpose() * n;
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& v : m.shape->vertices_m) top = std::max(top, n_body.dot(v));
  return top + at_origin;
}

// A core in the world frame: its vertices (one, the centre, for a sphere), triangles and
// unique edges (none for a sphere).
struct WorldCore {
  std::vector<Eigen::Vector3d> v;
  std::vector<std::array<int, 3>> tri;
  std::vector<std::array<int, 2>> edges;
};

WorldCore world_core(const Model& m, const btTransform& pose) {
  WorldCore c;
  Eigen::Vector3d x = origin_of(pose);
  if (m.shape->is_sphere) {
    c.v.push_back(x);
    return c;
  }
  Eigen::Matrix3d R = rotation_of(pose);
  for (const auto& v : m.shape->vertices_m) c.v.push_back(R * v + x);
  c.tri = m.shape->triangles;
  for (const auto& t : c.tri)
    for (int k = 0; k < 3; ++k) {
      int i = t[k], j = t[(k + 1) % 3];
      if (i < j) c.edges.push_back({i, j});  // each edge of a closed, oriented hull once
    }
  return c;
}

// Closest points of segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection, 2005,
// section 5.1.9), degenerate segments included.
std::pair<Eigen::Vector3d, Eigen::Vector3d> closest_segments(
    const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
    const Eigen::Vector3d& q2) {
  Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  constexpr double eps = 1e-300;
  if (a <= eps && e <= eps) return {p1, p2};
  if (a <= eps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    double c = d1.dot(r);
    if (e <= eps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return {p1 + d1 * s, p2 + d2 * t};
}

// The least distance between the points of two cores. `n` (a to b) and the upper bound
// `d_up` of GJK prune the features: the closest points p, q satisfy n.p >= min_b n.v - d_up
// and n.q <= max_a n.v + d_up, so features entirely outside these slabs are skipped.
struct Closest {
  double d2 = std::numeric_limits<double>::infinity();
  Eigen::Vector3d p, q;  // on a, on b
  void offer(const Eigen::Vector3d& pa, const Eigen::Vector3d& qb) {
    double d = (qb - pa).squaredNorm();
    if (d < d2) d2 = d, p = pa, q = qb;
  }
};

struct Slab {
  Eigen::Vector3d n;
  double a_from, b_to;  // a's features need n.x >= a_from somewhere; b's n.x <= b_to
};

// Each vertex of `from` against each triangle of `to`; `swap`: from is b (results swapped).
void vertices_on_triangles(const WorldCore& from, const WorldCore& to, const Slab& slab,
                           bool swap, Closest& best) {
  for (const auto& p : from.v) {
    double np = slab.n.dot(p);
    if (swap ? np > slab.b_to : np < slab.a_from) continue;
    for (const auto& t : to.tri) {
      const auto &x = to.v[t[0]], &y = to.v[t[1]], &z = to.v[t[2]];
      if (swap ? std::max({slab.n.dot(x), slab.n.dot(y), slab.n.dot(z)}) < slab.a_from
               : std::min({slab.n.dot(x), slab.n.dot(y), slab.n.dot(z)}) > slab.b_to)
        continue;
      Eigen::Vector3d q = geometry::closest_on_triangle(p, x, y, z);
      swap ? best.offer(q, p) : best.offer(p, q);
    }
  }
}

void edges_on_edges(const WorldCore& a, const WorldCore& b, const Slab& slab, Closest& best) {
  std::vector<std::array<int, 2>> near_b;
  for (const auto& e : b.edges)
    if (std::min(slab.n.dot(b.v[e[0]]), slab.n.dot(b.v[e[1]])) <= slab.b_to) near_b.push_back(e);
  for (const auto& ea : a.edges) {
    if (std::max(slab.n.dot(a.v[ea[0]]), slab.n.dot(a.v[ea[1]])) < slab.a_from) continue;
    for (const auto& eb : near_b) {
      auto [p, q] = closest_segments(a.v[ea[0]], a.v[ea[1]], b.v[eb[0]], b.v[eb[1]]);
      best.offer(p, q);
    }
  }
}

// The exact least distance between two separated convex cores: the minimum over each vertex
// of one against each triangle of the other, both ways, and over each edge of a against each
// edge of b (the closest pair of two disjoint polyhedra is vertex-face, face-vertex or
// edge-edge). O(V_a T_b + V_b T_a + E_a E_b) before pruning: fine for the rare fallback on
// hulls of a few hundred vertices.
Closest exact_closest(const WorldCore& a, const WorldCore& b, const Slab& slab) {
  Closest best;
  vertices_on_triangles(a, b, slab, false, best);
  vertices_on_triangles(b, a, slab, true, best);
  edges_on_edges(a, b, slab, best);
  if (a.tri.empty() && b.tri.empty()) best.offer(a.v[0], b.v[0]);
  return best;
}

PairGeometry two_spheres(const Model& ma, const btTransform& pose_a, const Model& mb,
                         const btTransform& pose_b) {
  Eigen::Vector3d xa = origin_of(pose_a), xb = origin_of(pose_b), d = xb - xa;
  double ra = ma.shape->equivalent_radius_m, rb = mb.shape->equivalent_radius_m;
  double dist = d.norm();
  PairGeometry g;
  g.n = dist > 0 ? Eigen::Vector3d(d / dist) : Eigen::Vector3d::UnitZ();  // coincident: any
  g.h_m = dist - ra - rb;
  g.c_a = xa + ra * g.n;
  g.c_b = xb - rb * g.n;
  return g;
}

// The centroid of the core's vertices within `tol` of its support along n (a face's, an
// edge's or a vertex's): the deepest points of an overlap.
Eigen::Vector3d support_centroid(const WorldCore& c, const Eigen::Vector3d& n, double tol) {
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& v : c.v) top = std::max(top, n.dot(v));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const auto& v : c.v)
    if (n.dot(v) >= top - tol) sum += v, ++count;
  return sum / count;
}

// Below this many edge pairs the edges' cross products are tried as separating axes too.
constexpr size_t kEdgeAxesUpTo = 40000;

// Overlapping cores: the penetration depth is the least overlap of the projections over all
// axes, and for polyhedra the least is on a face normal of either or on the cross product of
// an edge of each (the separating-axis theorem; Ericson 2005, section 5.2.1; Gottschalk et al.
// 1996). Bullet's EPA, at 0.1 mm, returned normals tens of degrees off for two overlapping
// cubes (tests/physics/test_pair_gap.cpp), so it only adds its normal as a candidate. The
// edge axes are skipped for hulls with more than kEdgeAxesUpTo edge pairs (the depth is then
// an upper bound; the shipped hulls have at most 32 vertices). h includes the margins.
PairGeometry penetration(const WorldCore& a, const WorldCore& b, double margins,
                         std::vector<Eigen::Vector3d> axes) {
  auto normals = [&](const WorldCore& c) {
    for (const auto& t : c.tri) {
      Eigen::Vector3d u = (c.v[t[1]] - c.v[t[0]]).cross(c.v[t[2]] - c.v[t[0]]);
      if (u.norm() > 0) axes.push_back(u.normalized());
    }
  };
  normals(a), normals(b);
  if (a.edges.size() * b.edges.size() <= kEdgeAxesUpTo)
    for (const auto& ea : a.edges)
      for (const auto& eb : b.edges) {
        Eigen::Vector3d u = (a.v[ea[1]] - a.v[ea[0]]).cross(b.v[eb[1]] - b.v[eb[0]]);
        double l = u.norm();
        if (l > 1e-12 * (a.v[ea[1]] - a.v[ea[0]]).norm() * (b.v[eb[1]] - b.v[eb[0]]).norm())
          axes.push_back(u / l);
      }
  if (axes.empty()) axes.push_back((b.v[0] - a.v[0]).normalized());  // a sphere's centre
  auto overlap = [&](const Eigen::Vector3d& n) {  // max_a n.v - min_b n.v
    double top = -std::numeric_limits<double>::infinity(), bottom = -top;
    for (const auto& v : a.v) top = std::max(top, n.dot(v));
    for (const auto& v : b.v) bottom = std::min(bottom, n.dot(v));
    return top - bottom;
  };
  PairGeometry g;
  double least = std::numeric_limits<double>::infinity();
  for (const auto& u : axes)
    for (const Eigen::Vector3d& n : {u, Eigen::Vector3d(-u)}) {
      double o = overlap(n);
      if (o < least) least = o, g.n = n;
    }
  g.h_m = -least - margins;
  double tol = 1e-9 * std::max((a.v[0] - b.v[0]).norm(), least);
  g.c_a = support_centroid(a, g.n, tol);
  g.c_b = support_centroid(b, -g.n, tol);
  return g;
}

// The certificate for GJK's core witnesses pa, pb: for its normal n (a to b), the cores'
// distance is at least min_b n.v - max_a n.v; if GJK's distance exceeds that by more than
// 0.01 nm, the distance is computed exactly. Fills g (h, n, the surface points).
void certify(long& fallbacks, const Model& ma, const btTransform& pose_a, const Model& mb,
             const btTransform& pose_b, const Eigen::Vector3d& pa, const Eigen::Vector3d& pb,
             PairGeometry& g) {
  const double margin_a = margin_of(ma), margin_b = margin_of(mb);
  double d = (pb - pa).norm();
  double top_a = core_support(ma, pose_a, g.n), bottom_b = -core_support(mb, pose_b, -g.n);
  Eigen::Vector3d p = pa, qb = pb;
  if (d - (bottom_b - top_a) > kCertifiedTo_m) {
    ++fallbacks;
    WorldCore a = world_core(ma, pose_a), b = world_core(mb, pose_b);
    double d_up = d * (1 + 1e-9) + 1e-15;
    Closest best = exact_closest(a, b, {g.n, bottom_b - d_up, top_a + d_up});
    if (!std::isfinite(best.d2)) {  // GJK's distance was no upper bound: search everything
      double inf = std::numeric_limits<double>::infinity();
      best = exact_closest(a, b, {g.n, -inf, inf});
    }
    d = std::sqrt(best.d2), p = best.p, qb = best.q;
    if (d > 0) g.n = (qb - p) / d;
  }
  g.h_m = d - margin_a - margin_b;
  g.c_a = p + margin_a * g.n;
  g.c_b = qb - margin_b * g.n;
}

}  // namespace

PairGapQuery::PairGapQuery() : impl_(std::make_unique<Impl>()) {}
PairGapQuery::~PairGapQuery() = default;
PairGapQuery::PairGapQuery(PairGapQuery&&) noexcept = default;
PairGapQuery& PairGapQuery::operator=(PairGapQuery&&) noexcept = default;

long PairGapQuery::exact_fallbacks() const { return impl_->fallbacks; }

PairGeometry PairGapQuery::operator()(const Model& ma, const btTransform& pose_a,
                                      const Model& mb, const btTransform& pose_b) {
  if (ma.shape->is_sphere && mb.shape->is_sphere) return two_spheres(ma, pose_a, mb, pose_b);
  Impl& q = *impl_;
  const double margin_a = margin_of(ma), margin_b = margin_of(mb);
  const btConvexShape *sa = ma.collision_shape.get(), *sb = mb.collision_shape.get();
  // Bullet's GJK of btGjkEpa2 on the cores (no margins): witnesses on a's core and b's.
  btGjkEpaSolver2::sResults r;
  PairGeometry g;
  if (btGjkEpaSolver2::Distance(sa, pose_a, sb, pose_b, q.axis, r)) {
    Eigen::Vector3d pa = eigen(r.witnesses[0]), pb = eigen(r.witnesses[1]);
    double d = (pb - pa).norm();
    if (d > 0) {
      g.n = (pb - pa) / d;
      q.axis = r.witnesses[0] - r.witnesses[1];
      certify(q.fallbacks, ma, pose_a, mb, pose_b, pa, pb, g);
      return g;
    }
  }
  // The cores overlap: the separating-axis depth (penetration()), EPA's normal one candidate.
  std::vector<Eigen::Vector3d> axes;
  if (btGjkEpaSolver2::Penetration(sa, pose_a, sb, pose_b, q.axis, r))
    axes.push_back(eigen(r.normal).normalized());
  g = penetration(world_core(ma, pose_a), world_core(mb, pose_b), margin_a + margin_b,
                  std::move(axes));
  g.c_a += margin_a * g.n, g.c_b -= margin_b * g.n;
  q.axis = btVector3(g.n.x(), g.n.y(), g.n.z());
  return g;
}

}  // namespace bubbledem
