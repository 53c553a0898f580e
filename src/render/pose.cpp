#include "render/pose.hpp"

#include <algorithm>

namespace bubbledem::render {
namespace {

// Index of the last sample with t_s <= t (0 if t is before the first).
size_t sample_at_or_before(const RunData& run, double t) {
  auto it = std::upper_bound(run.samples.begin(), run.samples.end(), t,
                             [](double v, const RunSample& s) { return v < s.t_s; });
  return it == run.samples.begin() ? 0 : size_t(it - run.samples.begin()) - 1;
}

}  // namespace

Pose pose_at(const RunData& run, double t) {
  t = std::clamp(t, run.t_first(), run.t_last());
  const size_t i = sample_at_or_before(run, t);
  const RunSample& a = run.samples[i];
  const RunSample& b = run.samples[std::min(i + 1, run.samples.size() - 1)];
  const double span = b.t_s - a.t_s;
  const double u = span > 0 ? (t - a.t_s) / span : 0;
  Pose p;
  p.t_s = t;
  p.x = a.x + u * (b.x - a.x);
  p.q = a.q.slerp(u, b.q).normalized();
  p.alpha_deg = a.alpha_deg + u * (b.alpha_deg - a.alpha_deg);
  p.attached = a.attached;
  p.stage = a.stage;
  return p;
}

std::vector<Eigen::Vector3d> path_until(const RunData& run, double t) {
  std::vector<Eigen::Vector3d> path;
  for (const auto& s : run.samples) {
    if (s.t_s >= t) break;
    path.push_back(s.x);
  }
  path.push_back(pose_at(run, t).x);
  return path;
}

}  // namespace bubbledem::render
