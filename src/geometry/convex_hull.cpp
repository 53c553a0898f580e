// Convex hull by Debian's Qhull (libqhull_r, the reentrant C library, in double precision;
// C. B. Barber, D. P. Dobkin, H. Huhdanpaa, "The Quickhull algorithm for convex hulls", ACM
// TOMS 22 (1996) 469-483): Qhull's facets cut into triangles by ear clipping. Why Qhull and
// not the project's former Quickhull (kept in tools/quickhull_hull.cpp for the benchmark):
// docs/shapes.md, "The convex hull: Qhull".
//
// Why not btConvexHullComputer: it rounds every input coordinate to a grid of 10216 steps per
// bounding-box axis and returns the rounded vertices, far from exact mass properties.
//
// Every hull vertex is an input point, bit for bit: a triangle's corners are taken from
// `points` by Qhull's point id, never from Qhull's own (possibly merged) geometry, and only
// the vertices of Qhull's facets are used (its coplanar and interior points never are).
#include "geometry/convex_hull.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <unordered_map>

#include "bubbledem/error.hpp"

extern "C" {
#include <libqhull_r/libqhull_r.h>
#include <libqhull_r/poly_r.h>
}

namespace bubbledem::geometry {
namespace {

using Eigen::Vector3d;

// Qhull's defaults in 3-d: facets that are coplanar or concave within round-off are merged
// (pre-merge 'C-0'). No 'Qt': its fan from one vertex folds over a merged facet that is
// non-convex within round-off; no joggle ('QJ' would make points on a face
// vertices), no scaling ('Qbb', 'QbB'), no 'Q12'.
char kOptions[] = "qhull";

// Qhull's messages (errors, warnings) go to memory, never to stderr.
class MessageBuffer {
 public:
  MessageBuffer() : file_(open_memstream(&data_, &size_)) {
    if (!file_) file_ = std::fopen("/dev/null", "w");
  }
  ~MessageBuffer() {
    if (file_) std::fclose(file_);
    std::free(data_);
  }
  MessageBuffer(const MessageBuffer&) = delete;
  MessageBuffer& operator=(const MessageBuffer&) = delete;
  FILE* file() const { return file_; }
  // Qhull's error message: the first line "QH6nnnn ..." it wrote (warnings, QH7nnnn, may
  // come before it), else its first line.
  std::string error_line() {
    std::fflush(file_);
    const std::string text = data_ ? std::string(data_, size_) : "";
    size_t at = text.rfind("QH6", 0) == 0 ? 0 : text.find("\nQH6");
    at = at == std::string::npos ? 0 : (at == 0 ? 0 : at + 1);
    return text.substr(at, text.find('\n', at) - at);
  }

 private:
  char* data_ = nullptr;
  size_t size_ = 0;
  FILE* file_ = nullptr;
};

// One Qhull context, freed on every path out.
class QhullContext {
 public:
  explicit QhullContext(FILE* messages) : qh_(std::make_unique<qhT>()) {
    QHULL_LIB_CHECK
    qh_zero(qh_.get(), messages);
  }
  ~QhullContext() {
    qh_freeqhull(qh_.get(), !qh_ALL);
    int still_long = 0, total_long = 0;
    qh_memfreeshort(qh_.get(), &still_long, &total_long);
  }
  QhullContext(const QhullContext&) = delete;
  QhullContext& operator=(const QhullContext&) = delete;
  qhT* get() const { return qh_.get(); }

 private:
  std::unique_ptr<qhT> qh_;
};

std::string degenerate_message(const std::string& source, const std::string& why) {
  return "mesh '" + source +
         "' is flat or degenerate: its points are coplanar (or collinear), so its convex hull "
         "has no volume; a solid needs at least four non-coplanar points (" + why + ")";
}

// Turn of a -> b -> c about the normal n (positive: counter-clockwise, a convex corner).
double turn(const Vector3d& a, const Vector3d& b, const Vector3d& c, const Vector3d& n) {
  return (b - a).cross(c - b).dot(n);
}

// Index i of a cycle whose corner (prev, i, next) is an ear: convex, and no other vertex of
// the cycle in it. If round-off leaves none, the most convex corner.
size_t find_ear(const std::vector<int>& cyc, const std::vector<Vector3d>& x, const Vector3d& n) {
  const size_t m = cyc.size();
  size_t best = 0;
  double best_turn = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < m; ++i) {
    const Vector3d &a = x[size_t(cyc[(i + m - 1) % m])], &b = x[size_t(cyc[i])],
                   &c = x[size_t(cyc[(i + 1) % m])];
    const double t = turn(a, b, c, n);
    if (t > best_turn) best_turn = t, best = i;
    if (t <= 0) continue;
    bool ear = true;
    for (size_t j = 0; j < m && ear; ++j) {
      const Vector3d& p = x[size_t(cyc[j])];
      if (j != i && j != (i + 1) % m && j != (i + m - 1) % m)
        ear = !(turn(a, b, p, n) > 0 && turn(b, c, p, n) > 0 && turn(c, a, p, n) > 0);
    }
    if (ear) return i;
  }
  return best;
}

// One facet's vertex cycle (counter-clockwise about its outward normal n) as triangles:
// a fan when the polygon is convex, else ear clipping. Qhull's merged facets are planar only
// within round-off, so a vertex a hair above the plane can sit inside the polygon (a dart);
// a fan would then fold, ears never overlap.
void triangulate(std::vector<int> cyc, const std::vector<Vector3d>& x, const Vector3d& n,
                 std::vector<std::array<int, 3>>& out) {
  const size_t m = cyc.size();
  bool convex = true;
  for (size_t i = 0; i < m && convex; ++i)
    convex = turn(x[size_t(cyc[i])], x[size_t(cyc[(i + 1) % m])], x[size_t(cyc[(i + 2) % m])], n) > 0;
  if (convex) {
    for (size_t i = 1; i + 1 < m; ++i) out.push_back({cyc[0], cyc[i], cyc[i + 1]});
    return;
  }
  while (cyc.size() > 3) {
    const size_t k = cyc.size(), i = find_ear(cyc, x, n);
    out.push_back({cyc[(i + k - 1) % k], cyc[i], cyc[(i + 1) % k]});
    cyc.erase(cyc.begin() + std::ptrdiff_t(i));
  }
  out.push_back({cyc[0], cyc[1], cyc[2]});
}

// Qhull's facets, each as its vertices in order around it (Qhull point ids, `ids`, facet k
// having `counts[k]` of them) and its outward unit normal. qh_facet3vertex reports an
// internal inconsistency by qh_errexit, which longjmps to qh->errexit, set here (unset, Qhull
// would print to stderr and exit the program): then false. No object with a destructor lives
// in this frame, so the jump skips none.
bool facet_cycles(qhT* qh, std::vector<int>& ids, std::vector<int>& counts, std::vector<Vector3d>& normals) {
  if (setjmp(qh->errexit)) {
    qh->NOerrexit = True;
    return false;
  }
  qh->NOerrexit = False;
  facetT* facet = nullptr;
  vertexT *vertex = nullptr, **vertexp = nullptr;
  FORALLfacets {
    setT* vertices = qh_facet3vertex(qh, facet);
    FOREACHvertex_(vertices) ids.push_back(qh_pointid(qh, vertex->point));
    counts.push_back(qh_setsize(qh, vertices));
    normals.emplace_back(facet->normal[0], facet->normal[1], facet->normal[2]);
    qh_settempfree(qh, &vertices);
  }
  qh->NOerrexit = True;
  return true;
}

// Qhull's facets as triangles over the input points, counter-clockwise seen from outside.
// qh_facet3vertex lists a facet's vertices around it (along its ridges; a simplicial facet by
// facet->toporient) clockwise from outside (qh_ORIENTclock == 0), so the cycle is reversed.
// That order is topological, hence consistent over the whole hull; a geometric test (the
// cycle's vector area against facet->normal) is not: on sliver facets of nearly collinear
// vertices (scan-like test, area 1e-15 of the hull's) the two disagree, and flipping them
// would open the mesh.
TriangleMesh collect(qhT* qh, const std::vector<Vector3d>& points, const std::string& source) {
  std::vector<int> ids, counts;
  std::vector<Vector3d> normals;
  if (!facet_cycles(qh, ids, counts, normals))
    throw InputError("mesh '" + source + "': Qhull could not list its convex hull's facets");
  TriangleMesh hull;
  std::unordered_map<int, int> index;  // Qhull point id -> hull vertex
  size_t next = 0;
  for (size_t k = 0; k < counts.size(); ++k) {
    std::vector<int> cyc;
    for (int j = 0; j < counts[k]; ++j) {
      const int id = ids[next++];
      if (id < 0 || size_t(id) >= points.size())
        throw InputError("mesh '" + source + "': Qhull returned a vertex that is not an input point");
      auto [it, inserted] = index.try_emplace(id, int(hull.vertices.size()));
      if (inserted) hull.vertices.push_back(points[size_t(id)]);
      cyc.push_back(it->second);
    }
    std::reverse(cyc.begin(), cyc.end());
    triangulate(cyc, hull.vertices, normals[k], hull.triangles);
  }
  return hull;
}

}  // namespace

TriangleMesh convex_hull(const std::vector<Eigen::Vector3d>& points, const std::string& source) {
  if (points.size() < 4)
    throw InputError("mesh '" + source + "' has " + std::to_string(points.size()) +
                     " distinct points; a solid needs at least four non-coplanar points");
  std::vector<coordT> coords;  // a copy: Qhull gets a mutable array, `points` stays untouched
  coords.reserve(3 * points.size());
  for (const auto& p : points) {
    if (!p.allFinite()) throw InputError("mesh '" + source + "' has a non-finite coordinate");
    coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  }
  // Qhull reports copies of one point as an internal error (QH6421), not as flat input.
  if (std::all_of(points.begin(), points.end(), [&](const Vector3d& p) { return p == points[0]; }))
    throw InputError(degenerate_message(source, "all its points are the same"));
  MessageBuffer messages;
  QhullContext context(messages.file());
  qhT* qh = context.get();
  const int code = qh_new_qhull(qh, 3, int(points.size()), coords.data(), False, kOptions,
                                nullptr, messages.file());
  if (code == qh_ERRsingular)
    throw InputError(degenerate_message(source, "Qhull: " + messages.error_line()));
  if (code != qh_ERRnone)
    throw InputError("mesh '" + source + "': Qhull could not build its convex hull (exit code " +
                     std::to_string(code) + "): " + messages.error_line());
  return collect(qh, points, source);
}

}  // namespace bubbledem::geometry
