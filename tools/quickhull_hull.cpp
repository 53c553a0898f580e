// The project's former convex hull (src/geometry/convex_hull.cpp until issue 15 switched it to
// Qhull), kept verbatim apart from its name for tools/bench_convex_hull only, which times it
// beside Qhull (docs/shapes.md, "The convex hull: Qhull").
//
// Quickhull in double precision (C. B. Barber, D. P. Dobkin, H. Huhdanpaa, "The Quickhull
// algorithm for convex hulls", ACM TOMS 22 (1996) 469-483), triangle faces. Every hull vertex
// is an input point, bit for bit; points within eps = 1e-11 x (bounding diagonal) of a face
// count as on it. It folds on near-degenerate scans (the docs section above).
#include "quickhull_hull.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <unordered_map>

#include "bubbledem/error.hpp"

namespace bubbledem::tools {
namespace {

using geometry::TriangleMesh;
using Eigen::Vector3d;

struct Face {
  std::array<int, 3> v{};  // counter-clockwise seen from outside
  std::array<int, 3> adj{-1, -1, -1};  // adj[i]: face across edge v[i] -> v[i+1]
  Vector3d n;              // unit outward normal
  double d = 0;            // n . x = d on the face
  std::vector<int> outside;  // points strictly above this face
  bool alive = true;
};

std::string degenerate_message(const std::string& source) {
  return "mesh '" + source +
         "' is flat or degenerate: its points are coplanar (or collinear), so its convex hull "
         "has no volume; a solid needs at least four non-coplanar points";
}

class Quickhull {
 public:
  Quickhull(const std::vector<Vector3d>& p, const std::string& source) : p_(p), source_(source) {
    Vector3d lo = p.front(), hi = lo;
    for (const auto& x : p) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
    eps_ = 1e-11 * (hi - lo).norm();
  }

  TriangleMesh run() {
    initial_simplex();
    while (!pending_.empty()) {
      const int f = pending_.back();
      pending_.pop_back();
      if (faces_[f].alive && !faces_[f].outside.empty()) add_point(f);
    }
    return collect();
  }

 private:
  double height(int f, int i) const { return faces_[f].n.dot(p_[i]) - faces_[f].d; }

  // Slots of deleted faces are reused, so memory stays proportional to the hull.
  int make_face(int a, int b, int c) {
    Face f;
    f.v = {a, b, c};
    f.n = (p_[b] - p_[a]).cross(p_[c] - p_[a]).normalized();
    f.d = f.n.dot(p_[a]);
    if (free_.empty()) {
      faces_.push_back(std::move(f));
      return int(faces_.size()) - 1;
    }
    const int slot = free_.back();
    free_.pop_back();
    faces_[slot] = std::move(f);
    return slot;
  }

  int farthest_from(const std::function<double(const Vector3d&)>& dist) const {
    int best = 0;
    double best_d = -1;
    for (int i = 0; i < int(p_.size()); ++i)
      if (const double d = dist(p_[i]); d > best_d) best_d = d, best = i;
    return best;
  }

  void initial_simplex() {
    const int a = farthest_from([&](const Vector3d& x) { return x.x(); });  // any extreme point
    const int b = farthest_from([&](const Vector3d& x) { return (x - p_[a]).norm(); });
    const Vector3d ab = (p_[b] - p_[a]).normalized();
    const int c = farthest_from([&](const Vector3d& x) { return ab.cross(x - p_[a]).norm(); });
    const Vector3d nrm = ab.cross(p_[c] - p_[a]).normalized();
    const int d = farthest_from([&](const Vector3d& x) { return std::abs(nrm.dot(x - p_[a])); });
    if ((p_[b] - p_[a]).norm() <= eps_ || ab.cross(p_[c] - p_[a]).norm() <= eps_ ||
        !nrm.allFinite() || std::abs(nrm.dot(p_[d] - p_[a])) <= 1e3 * eps_)
      throw InputError(degenerate_message(source_));
    std::array<int, 4> s = {a, b, c, d};
    if (nrm.dot(p_[d] - p_[a]) > 0) std::swap(s[1], s[2]);  // d below face (a, b, c)
    // Faces of the tetrahedron s0 s1 s2 s3, each counter-clockwise from outside.
    const int f0 = make_face(s[0], s[1], s[2]), f1 = make_face(s[0], s[3], s[1]),
              f2 = make_face(s[1], s[3], s[2]), f3 = make_face(s[2], s[3], s[0]);
    faces_[f0].adj = {f1, f2, f3};
    faces_[f1].adj = {f3, f2, f0};
    faces_[f2].adj = {f1, f3, f0};
    faces_[f3].adj = {f2, f1, f0};
    std::vector<int> all(p_.size());
    std::iota(all.begin(), all.end(), 0);
    assign(all, {f0, f1, f2, f3});
  }

  // Each point goes to the first face it lies above; the others are inside and dropped.
  void assign(const std::vector<int>& points, const std::vector<int>& faces) {
    for (int i : points)
      for (int f : faces)
        if (height(f, i) > eps_) {
          faces_[f].outside.push_back(i);
          break;
        }
    for (int f : faces)
      if (!faces_[f].outside.empty()) pending_.push_back(f);
  }

  struct HorizonEdge {
    int a, b, outer;  // edge a -> b of a visible face; `outer` the hidden face across it
  };

  // Depth-first over the faces visible from point `eye`, listing the horizon edges in order.
  void find_visible(int f, int eye, std::vector<int>& visible, std::vector<HorizonEdge>& horizon,
                    int from_edge) {
    faces_[f].alive = false;  // marks "visible"; visible faces are deleted anyway
    visible.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const int e = (from_edge + k) % 3;
      const int g = faces_[f].adj[e];
      if (!faces_[g].alive) continue;
      if (height(g, eye) > eps_) {
        const int a = faces_[f].v[(e + 1) % 3];  // enter g through the edge b -> a
        int back = 0;
        while (faces_[g].v[back] != a) ++back;
        find_visible(g, eye, visible, horizon, back + 1);
      } else {
        horizon.push_back({faces_[f].v[e], faces_[f].v[(e + 1) % 3], g});
      }
    }
  }

  void add_point(int f) {
    const auto& out = faces_[f].outside;
    const int eye = *std::max_element(out.begin(), out.end(),
                                      [&](int i, int j) { return height(f, i) < height(f, j); });
    std::vector<int> visible;
    std::vector<HorizonEdge> horizon;
    find_visible(f, eye, visible, horizon, 0);
    std::vector<int> orphans;
    for (int g : visible) {
      for (int i : faces_[g].outside)
        if (i != eye) orphans.push_back(i);
      std::vector<int>().swap(faces_[g].outside);
      free_.push_back(g);
    }
    std::vector<int> fresh;
    for (const auto& h : horizon) fresh.push_back(make_face(h.a, h.b, eye));
    link(horizon, fresh);
    assign(orphans, fresh);
  }

  // New face k spans horizon edge a_k -> b_k and the eye; the horizon is a closed loop.
  void link(const std::vector<HorizonEdge>& horizon, const std::vector<int>& fresh) {
    std::vector<std::pair<int, int>> starting_at;  // (horizon vertex a_k, new face k), sorted
    for (size_t k = 0; k < horizon.size(); ++k) starting_at.emplace_back(horizon[k].a, fresh[k]);
    std::sort(starting_at.begin(), starting_at.end());
    for (size_t k = 0; k < horizon.size(); ++k) {
      const HorizonEdge& h = horizon[k];
      Face& nf = faces_[fresh[k]];
      nf.adj[0] = h.outer;
      // Across b -> eye: the new face whose horizon edge starts at b.
      nf.adj[1] = std::lower_bound(starting_at.begin(), starting_at.end(), std::pair(h.b, -1))->second;
      for (int e = 0; e < 3; ++e)
        if (faces_[h.outer].v[e] == h.b) faces_[h.outer].adj[e] = fresh[k];
    }
    for (size_t k = 0; k < horizon.size(); ++k) {
      const int next = faces_[fresh[k]].adj[1];
      faces_[next].adj[2] = fresh[k];  // across eye -> a of `next`
    }
  }

  TriangleMesh collect() const {
    TriangleMesh hull;
    std::unordered_map<int, int> index;
    for (const auto& f : faces_) {
      if (!f.alive) continue;
      std::array<int, 3> t;
      for (int k = 0; k < 3; ++k) {
        auto [it, inserted] = index.try_emplace(f.v[k], int(hull.vertices.size()));
        if (inserted) hull.vertices.push_back(p_[f.v[k]]);
        t[k] = it->second;
      }
      hull.triangles.push_back(t);
    }
    return hull;
  }

  const std::vector<Vector3d>& p_;
  std::string source_;
  double eps_ = 0;
  std::vector<Face> faces_;
  std::vector<int> pending_;  // faces that may have outside points
  std::vector<int> free_;     // reusable slots of deleted faces
};

}  // namespace

TriangleMesh quickhull_convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& source) {
  if (points.size() < 4)
    throw InputError("mesh '" + source + "' has " + std::to_string(points.size()) +
                     " distinct points; a solid needs at least four non-coplanar points");
  for (const auto& p : points)
    if (!p.allFinite()) throw InputError("mesh '" + source + "' has a non-finite coordinate");
  return Quickhull(points, source).run();
}

}  // namespace bubbledem::tools
