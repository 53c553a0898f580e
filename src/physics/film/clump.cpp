// film.model = "clump" (docs/clump.md; docs/model.md, "the particle as a clump"): the particle
// as PFC3D builds it, a rigid set of spherical pebbles, each a contact of its own under the
// paper's laws with its own radius r_i: R*_i = r_i R_b / (r_i + R_b), the gap
// h_i = |c_i - o| - R_b - r_i along the line of centres, acting at the pebble's point closest to
// the bubble; after that pebble's film ruptures, the capillary and pressure forces with alpha_i
// from its own penetration (clump.capillary = "pebble", PFC's) or once with the particle's R
// at the deepest pebble ("particle"). A row for the closest pebble always and for every other
// pebble with h_i < h_L; pebbles are kept sorted by |c_i| + r_i, so that the triangle
// inequality h_i >= |o| - |c_i| - r_i - R_b (o the bubble centre in the body frame) ends the
// search at the first pebble that cannot be within h_L.
#include "physics/film/clump.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <utility>

#include "bubbledem/error.hpp"
#include "bubbledem/geometry/clump.hpp"
#include "bubbledem/physics/model.hpp"
#include "physics/film/paper.hpp"
#include "physics/forces.hpp"

namespace bubbledem {
namespace {

// One pebble at one pose (world frame).
struct PebbleContact {
  int index = 0;  // into the law's pebbles
  double h_m = 0;
  Eigen::Vector3d centre, normal;  // normal: unit, from the bubble centre to the pebble's
};

struct ClumpWorkspace final : FilmWorkspace {
  std::vector<FilmState> films;  // per pebble, in the law's order
  // The pose the contacts below were measured at, the closest pebble first, then every other
  // pebble with h_i < h_L in the law's order.
  Eigen::Vector3d x = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();
  std::vector<PebbleContact> contacts;
  std::vector<int> attached;      // the pebbles whose film has ruptured, in rupture order
  std::vector<double> alpha_old;  // their alpha_i before the step (update_films)
};

// What a step needs of a pebble beyond its centre and radius, computed once per case.
struct PebbleConstants {
  double centre_norm = 0;  // |c_i| in the body frame (the search's bound)
  double R_star = 0;       // r_i R_b / (r_i + R_b)
};

class ClumpFilm final : public FilmLaw {
 public:
  ClumpFilm(std::vector<Pebble> pebbles, double viscosity_Pa_s, double bubble_radius_m)
      : pebbles_(std::move(pebbles)), pebble_drag_body_(pebble_drag(pebbles_, viscosity_Pa_s)) {
    std::stable_sort(pebbles_.begin(), pebbles_.end(), [](const Pebble& a, const Pebble& b) {
      return a.centre.norm() + a.radius > b.centre.norm() + b.radius;
    });
    for (const Pebble& b : pebbles_)
      constants_.push_back({b.centre.norm(), b.radius * bubble_radius_m / (b.radius + bubble_radius_m)});
  }
  const char* name() const override { return "clump"; }

  std::unique_ptr<FilmWorkspace> workspace(const Model&) const override {
    auto w = std::make_unique<ClumpWorkspace>();
    w->films.resize(pebbles_.size());
    return w;
  }

  void add_rows(const FilmContext& c, FilmWorkspace* w, ForceAssembly& a) const override {
    add_pebble_rows(c, w, a);
  }
  void add_attached_rows(const FilmContext& c, FilmWorkspace* w, ForceAssembly& a) const override {
    add_pebble_rows(c, w, a);
  }

  void measure_contact(const Model& m, State& s) const override {
    auto& w = static_cast<ClumpWorkspace&>(*s.film_workspace);
    const ParticleState p = s.particle();
    measure(m, p.x, s.rotation(), w);
    const PebbleContact& closest = w.contacts.front();
    s.gap = {closest.h_m, closest.centre - pebbles_[closest.index].radius * closest.normal,
             closest.normal};
    update_films(m, s, w);
  }

  void add_drag(const FilmContext& c, ForceAssembly& a) const override {
    if (c.m.params.clump_drag == ClumpDrag::particle) return FilmLaw::add_drag(c, a);
    const Eigen::Matrix3d& rotation = c.rotation;
    // The body frame's sum (pebble_drag) turned to the world: C = T C_body T^T, T = diag(R, R)
    // (skew(R b) = R skew(b) R^T).
    Mat6 T = Mat6::Zero();
    T.topLeftCorner<3, 3>() = rotation;
    T.bottomRightCorner<3, 3>() = rotation;
    a.C_drag += T * pebble_drag_body_ * T.transpose();
    a.sphere_drag = false;
  }

 private:
  std::vector<Pebble> pebbles_;
  std::vector<PebbleConstants> constants_;  // per pebble, in pebbles_' order

  Mat6 pebble_drag_body_;  // clump.drag = "pebble": the drag matrix in the body frame

  static Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d k;
    k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return k;
  }

  // Stokes drag on every pebble at its centre, 6 pi mu r_i (v + omega x b_i), and its
  // rotational drag 8 pi mu r_i^3 omega: C = sum_i J_i^T (6 pi mu r_i) J_i, J_i = [I, -skew(b_i)],
  // b_i the pebble's centre in the body frame. Once per case, not per step.
  static Mat6 pebble_drag(const std::vector<Pebble>& pebbles, double mu) {
    Mat6 C = Mat6::Zero();
    for (const Pebble& b : pebbles) {
      Eigen::Matrix<double, 3, 6> J;
      J << Eigen::Matrix3d::Identity(), -skew(b.centre);
      C += forces::stokes_drag_coefficient_N_s_m(mu, b.radius) * J.transpose() * J;
      C.bottomRightCorner<3, 3>() +=
          forces::rotational_drag_coefficient_N_m_s(mu, b.radius) * Eigen::Matrix3d::Identity();
    }
    return C;
  }

  // A pebble's gap and centre; the normal (a division) is contact_of's, for the pebbles kept.
  PebbleContact gap_of(int i, const Eigen::Vector3d& x, const Eigen::Matrix3d& R, double R_b,
                       double& distance) const {
    PebbleContact k;
    k.index = i;
    k.centre = x + R * pebbles_[i].centre;
    distance = k.centre.norm();
    k.h_m = distance - R_b - pebbles_[i].radius;
    return k;
  }
  PebbleContact contact_of(int i, const Eigen::Vector3d& x, const Eigen::Matrix3d& R,
                           double R_b) const {
    double distance = 0;
    PebbleContact k = gap_of(i, x, R, R_b, distance);
    k.normal = k.centre / distance;
    return k;
  }

  // The pebbles' contacts at a pose (see ClumpWorkspace::contacts), measured once per pose.
  void measure(const Model& m, const Eigen::Vector3d& x, const Eigen::Matrix3d& R,
               ClumpWorkspace& w) const {
    if (w.x == x && w.rotation == R && !w.contacts.empty()) return;
    const double R_b = m.params.bubble_radius_m, h_L = m.derived.h_L;
    const double o = x.norm();  // |bubble centre - x|, the same in the body frame
    w.contacts.clear();
    int closest = 0;
    double h_closest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(pebbles_.size()); ++i) {
      const double bound = o - constants_[i].centre_norm - pebbles_[i].radius - R_b;
      // No later pebble (sorted) can be within h_L or nearer than the nearest found.
      if (bound >= std::max(h_L, h_closest)) break;
      double distance = 0;
      PebbleContact k = gap_of(i, x, R, R_b, distance);
      if (k.h_m < h_closest) h_closest = k.h_m, closest = i;
      if (!(k.h_m < h_L)) continue;
      k.normal = k.centre / distance;
      w.contacts.push_back(k);
    }
    auto at = std::find_if(w.contacts.begin(), w.contacts.end(),
                           [&](const PebbleContact& k) { return k.index == closest; });
    if (at == w.contacts.end())
      w.contacts.insert(w.contacts.begin(), contact_of(closest, x, R, R_b));
    else
      std::rotate(w.contacts.begin(), at, at + 1);
    w.x = x;
    w.rotation = R;
  }

  // Rupture per pebble (h_i <= h_crit), alpha_i, and the particle's film: attached once any
  // pebble is (D at the first), alpha the largest alpha_i, its rate the fastest-changing
  // alpha_i's (E once every attached pebble's alpha_i is steady).
  void update_films(const Model& m, State& s, ClumpWorkspace& w) const {
    const Derived& d = m.derived;
    const bool per_pebble = m.params.clump_capillary == ClumpCapillary::pebble;
    const PebbleContact* deepest = nullptr;
    for (const PebbleContact& k : w.contacts) {
      FilmState& f = w.films[k.index];
      if (!f.attached && k.h_m <= d.h_crit) f.attached = true, w.attached.push_back(k.index);
      if (f.attached && (!deepest || k.h_m < deepest->h_m)) deepest = &k;
    }
    w.alpha_old.clear();
    for (int i : w.attached) w.alpha_old.push_back(std::exchange(w.films[i].alpha_rad, 0.0));
    double alpha_max = 0;
    for (const PebbleContact& k : w.contacts) {  // a pebble out of range holds no contact line
      FilmState& f = w.films[k.index];
      if (!f.attached || !(per_pebble || &k == deepest)) continue;
      const double radius = per_pebble ? pebbles_[k.index].radius : d.R;
      f.alpha_rad = forces::central_angle_rad(d.h_crit - k.h_m, radius);
      alpha_max = std::max(alpha_max, f.alpha_rad);
    }
    // "particle": one alpha, whichever pebble is the deepest; "pebble": the fastest alpha_i.
    double rate = !per_pebble && s.dt_s > 0 ? (alpha_max - s.film.alpha_rad) / s.dt_s : 0;
    for (size_t j = 0; j < w.attached.size() && per_pebble && s.dt_s > 0; ++j) {
      const double r = (w.films[w.attached[j]].alpha_rad - w.alpha_old[j]) / s.dt_s;
      if (std::abs(r) > std::abs(rate)) rate = r;
    }
    const bool was_attached = s.film.attached;
    s.film.attached = was_attached || !w.attached.empty();
    s.ruptured_this_step = s.film.attached && !was_attached;
    s.film.alpha_rad = alpha_max;
    s.alpha_rate_rad_s = rate;
  }

  void add_pebble_rows(const FilmContext& c, FilmWorkspace* workspace, ForceAssembly& a) const {
    if (!workspace) {  // a caller without the trajectory's workspace: a fresh one
      ClumpWorkspace local;
      local.films.resize(pebbles_.size());
      return add_pebble_rows(c, &local, a);
    }
    auto* w = static_cast<ClumpWorkspace*>(workspace);
    if (w->films.empty()) w->films.resize(pebbles_.size());
    measure(c.m, c.s.x, c.rotation, *w);
    a.rows.reserve(a.rows.size() + w->contacts.size());
    const Eigen::Vector3d& n_ref = w->contacts.front().normal;
    const bool per_pebble = c.m.params.clump_capillary == ClumpCapillary::pebble;
    for (const PebbleContact& k : w->contacts) {
      const FilmState& f = w->films[k.index];
      const double r = pebbles_[k.index].radius, along = k.normal.dot(n_ref);
      const Eigen::Vector3d point = k.centre - r * k.normal;
      const FilmContext pebble{c.m, c.s, c.rotation, c.gap, f};
      if (!f.attached) {
        const double R_star = constants_[k.index].R_star;
        add_sphere_film_row(pebble, {point, k.normal, k.h_m, R_star}, a, R_star, along, true);
      } else if (f.alpha_rad > 0 || per_pebble) {
        add_attached_row(pebble, point, k.normal, k.h_m, per_pebble ? r : c.m.derived.R, f, a,
                         along, true);
      }
    }
  }
};

}  // namespace

std::shared_ptr<const FilmLaw> make_clump_film(const Params& p, const Shape& shape) {
  std::vector<Pebble> pebbles = geometry::clump_pebbles(p, shape);
  if (pebbles.empty())
    throw InputError(fmt::format("film.model = \"clump\": shape '{}' gave no pebbles", shape.name));
  return std::make_shared<const ClumpFilm>(std::move(pebbles), p.viscosity_Pa_s,
                                           p.bubble_radius_m);
}

}  // namespace bubbledem
