#include "run/swarm_pairs.hpp"

#include <algorithm>
#include <cmath>

#include "bubbledem/physics/pair_contact.hpp"

namespace bubbledem {
namespace {


using Row6 = Eigen::Matrix<double, 1, 6>;

constexpr double kBoxUnitsPerMetre = 1e6;

// The normal velocity of the body's point at r along n, as a row: v_n = J u, J = [n, r x n].
Row6 normal_row(const Eigen::Vector3d& n, const Eigen::Vector3d& r) {
  Row6 J;
  J << n.transpose(), r.cross(n).transpose();
  return J;
}

Vec6 wrench(const Eigen::Vector3d& f, const Eigen::Vector3d& r) {
  Vec6 w;
  w << f, r.cross(f);
  return w;
}

Vec6 velocity(const StepWork& w) { return w.u; }

// One side's terms, its normal n_self pointing at the other body and both rows along n_self:
// the force on it is -(spring - c v_n) n_self with v_n = J_other u_other - J_self u_self' (the
// other's normal velocity minus its own, the same number from either side). The damping is
// implicit in the own velocity and explicit in the other's: for the pair's relative velocity
// that is the trapezoidal rule (docs/swarm.md, "The step"). The spring is explicit: with the
// pose advanced by the new velocity it is symplectic Euler, which keeps a collision's energy;
// an implicit spring would damp it numerically by k dt (e = 1 rebounding at 0.8 at a
// twentieth of the contact period).
void add_side(PairTerms& t, const PairNormalLaw& law, const Row6& J_self, const Row6& J_other,
              const Vec6& u_other, const Vec6& friction) {
  t.any = true;
  t.C += law.damping_N_s_m * J_self.transpose() * J_self;
  t.F += (-law.spring_N + law.damping_N_s_m * J_other.dot(u_other)) * J_self.transpose() + friction;
}

double interaction_range_m(const PairSettings& s, const PairBodies& b) {
  return s.lubrication ? s.lubrication_range_diameters * 2 * std::min(b.radius_a_m, b.radius_b_m) : 0;
}

}  // namespace

PairFinder::PairFinder(const std::vector<double>& reach_m)
    : reach_m_(reach_m), ids_(reach_m.size()), proxies_(reach_m.size(), nullptr) {
  for (size_t i = 0; i < ids_.size(); ++i) ids_[i] = static_cast<int>(i);
}

PairFinder::~PairFinder() {
  for (auto* p : proxies_)
    if (p) broadphase_.destroyProxy(p, nullptr);
}

void PairFinder::remove(int i) {
  if (!proxies_[i]) return;
  broadphase_.destroyProxy(proxies_[i], nullptr);
  proxies_[i] = nullptr;
  reach_m_[i] = -1;
}

std::vector<std::pair<int, int>> PairFinder::candidates(const std::vector<Eigen::Vector3d>& x_m) {
  for (size_t i = 0; i < x_m.size(); ++i) {
    if (reach_m_[i] < 0) continue;
    // In micrometres: the tree fattens its leaves by a fixed margin of 0.05 (Bullet's units,
    // metres for most users: DBVT_BP_MARGIN), which in metres would be a box of 5 cm about
    // every particle and every pair a candidate.
    const btVector3 lo = (to_bt(x_m[i]) - btVector3(1, 1, 1) * reach_m_[i]) * kBoxUnitsPerMetre;
    const btVector3 hi = (to_bt(x_m[i]) + btVector3(1, 1, 1) * reach_m_[i]) * kBoxUnitsPerMetre;
    if (!proxies_[i])
      proxies_[i] = broadphase_.createProxy(lo, hi, SPHERE_SHAPE_PROXYTYPE, &ids_[i], 1, 1, nullptr);
    else
      broadphase_.setAabb(proxies_[i], lo, hi, nullptr);
  }
  broadphase_.calculateOverlappingPairs(nullptr);
  const btBroadphasePairArray& found = broadphase_.getOverlappingPairCache()->getOverlappingPairArray();
  std::vector<std::pair<int, int>> out;
  out.reserve(found.size());
  for (int k = 0; k < found.size(); ++k) {
    int i = *static_cast<int*>(found[k].m_pProxy0->m_clientObject);
    int j = *static_cast<int*>(found[k].m_pProxy1->m_clientObject);
    // The tree pairs its leaves' fattened boxes and prunes stale pairs a few per call: keep
    // exactly the pairs whose boxes overlap now, whatever the tree's history.
    if ((x_m[i] - x_m[j]).cwiseAbs().maxCoeff() <= reach_m_[i] + reach_m_[j])
      out.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// The contact point's velocity of a relative to b's.
Eigen::Vector3d relative_point_velocity(const Vec6& u_a, const Eigen::Vector3d& r_a, const Vec6& u_b,
                                        const Eigen::Vector3d& r_b) {
  return (u_a.head<3>() + u_a.tail<3>().cross(r_a)) - (u_b.head<3>() + u_b.tail<3>().cross(r_b));
}

// The tangential force on a: the spring's law (its stretch carried to the present tangent
// plane, cut when sliding, zero when the contact is not pressed) or, without a spring, the
// regularized viscous law. Sets st.spring_on: whether the step's end advances the stretch.
Eigen::Vector3d friction_on_a(const PairSettings& s, PairState& st, const PairNormalLaw& law,
                              const PairBodies& bodies, double h_m, double normal_force_N,
                              const Eigen::Vector3d& v_t) {
  const double k_t = pair_tangential_stiffness_N_m(s, bodies, h_m);
  st.spring_on = k_t > 0 && s.friction_coefficient * normal_force_N > 0;
  if (k_t <= 0) return pair_friction_on_a_N(s, normal_force_N, law.damping_N_s_m, v_t);
  const TangentialOutcome t = pair_tangential_force(
      s, normal_force_N, k_t, law.damping_N_s_m, rotated_stretch_m(st.stretch_m, st.n), v_t);
  st.stretch_m = t.stretch_m;
  return t.force_on_a_N;
}

}  // namespace

PairOutcome add_pair_terms(const PairSettings& s, PairState& state, PairSide a, PairSide b) {
  PairOutcome out;
  const PairGeometry g = state.query(*a.model, a.state->pose, *b.model, b.state->pose);
  const PairBodies bodies{a.model->derived.mass_kg, b.model->derived.mass_kg, a.model->derived.R,
                          b.model->derived.R, a.model->params.viscosity_Pa_s};
  state.spring_on = false;
  if (g.h_m >= 0) state.stretch_m.setZero();  // apart: the spring lets go
  if (g.h_m > 0 && g.h_m >= interaction_range_m(s, bodies)) return out;
  out.in_range = true;
  const PairNormalLaw law = pair_normal_law(s, bodies, g.h_m);
  const Eigen::Vector3d c = g.contact();
  state.n = g.n;
  state.r_a = c - a.work->p.x;
  state.r_b = c - b.work->p.x;
  const Row6 J_a = normal_row(g.n, state.r_a), J_b = normal_row(g.n, state.r_b);
  const Vec6 u_a = velocity(*a.work), u_b = velocity(*b.work);
  const double v_n = J_b.dot(u_b) - J_a.dot(u_a);  // b's normal velocity relative to a's
  Vec6 friction_a = Vec6::Zero(), friction_b = Vec6::Zero();
  if (law.in_contact) {
    const Eigen::Vector3d v_rel = relative_point_velocity(u_a, state.r_a, u_b, state.r_b);
    const Eigen::Vector3d f_t = friction_on_a(s, state, law, bodies, g.h_m,
                                              law.spring_N - law.damping_N_s_m * v_n,
                                              v_rel - v_rel.dot(g.n) * g.n);
    friction_a = wrench(f_t, state.r_a);
    friction_b = wrench(-f_t, state.r_b);
    out.in_contact = true;
    out.overlap_fraction = -g.h_m / bodies.reduced_radius_m();
  }
  add_side(a.work->pair, law, J_a, J_b, u_b, friction_a);    // a's normal towards b: +n
  add_side(b.work->pair, law, -J_b, -J_a, u_a, friction_b);  // b's: -n, both rows turn
  out.step_limit_s = pair_step_limit_s(s, bodies, g.h_m, v_n, a.model->params.gap_fraction);
  return out;
}

void advance_pair_spring(PairState& st, const Vec6& u_a_new, const Vec6& u_b_new, double dt_s) {
  const Eigen::Vector3d v = relative_point_velocity(u_a_new, st.r_a, u_b_new, st.r_b);
  st.stretch_m += (v - v.dot(st.n) * st.n) * dt_s;
}

void PairQueries::keep_only(const std::vector<std::pair<int, int>>& pairs) {
  for (auto it = states_.begin(); it != states_.end();)
    it = std::binary_search(pairs.begin(), pairs.end(), it->first) ? std::next(it) : states_.erase(it);
}

}  // namespace bubbledem
