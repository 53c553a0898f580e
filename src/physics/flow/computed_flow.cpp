// The interpolated computed flow (computed_flow.hpp): bicubic Hermite on (eta, theta).
#include "bubbledem/physics/computed_flow.hpp"

#include <algorithm>
#include <cmath>

namespace bubbledem {
namespace {

// Node derivatives per grid step along one line: central inside, second-order one-sided at
// the ends unless `even` (a function even about the end: derivative 0).
void line_derivative(const double* f, double* d, int n, int stride, bool even) {
  for (int m = 0; m < n; ++m) {
    const double* p = f + m * stride;
    if (m > 0 && m < n - 1)
      d[m * stride] = 0.5 * (p[stride] - p[-stride]);
    else if (even)
      d[m * stride] = 0;
    else if (m == 0)
      d[0] = 0.5 * (-3 * p[0] + 4 * p[stride] - p[2 * stride]);
    else
      d[m * stride] = 0.5 * (3 * p[0] - 4 * p[-stride] + p[-2 * stride]);
  }
}

// f(i, j) / sin^k(theta_j), the axis values from the even extrapolation (4 f_1 - f_2) / 3.
std::vector<double> divide_by_sine(const NsSolution& s, const std::vector<double>& f, int k) {
  const int nr = s.grid.n_r, nt = s.grid.n_theta;
  std::vector<double> out(f.size());
  for (int i = 0; i < nr; ++i) {
    double* row = out.data() + std::size_t(i) * nt;
    for (int j = 1; j < nt - 1; ++j) row[j] = f[std::size_t(i) * nt + j] / std::pow(std::sin(s.theta(j)), k);
    row[0] = (4 * row[1] - row[2]) / 3;
    row[nt - 1] = (4 * row[nt - 2] - row[nt - 3]) / 3;
  }
  return out;
}

// 1D cubic Hermite basis at t in [0, 1]: value weights (h00, h10, h01, h11), their first and
// second derivatives.
struct Hermite {
  double v[4], d[4], dd[4];
  explicit Hermite(double t) {
    const double t2 = t * t, t3 = t2 * t;
    v[0] = 2 * t3 - 3 * t2 + 1, v[1] = t3 - 2 * t2 + t, v[2] = -2 * t3 + 3 * t2, v[3] = t3 - t2;
    d[0] = 6 * t2 - 6 * t, d[1] = 3 * t2 - 4 * t + 1, d[2] = -6 * t2 + 6 * t, d[3] = 3 * t2 - 2 * t;
    dd[0] = 12 * t - 6, dd[1] = 6 * t - 4, dd[2] = 6 - 12 * t, dd[3] = 6 * t - 2;
  }
};

// g = psi / sin^2 and its derivatives in (r, theta).
struct StreamSample {
  double g, g_r, g_t, g_rr, g_rt, g_tt;
};

// The velocity and its derivatives from g: u_r = -(2 cos g + sin g_t) / r^2,
// u_theta = sin g_r / r (computed_flow.hpp).
void velocity_from_stream(const StreamSample& s, double r, double theta, FlowLocal& out) {
  const double sn = std::sin(theta), cs = std::cos(theta), r2 = r * r;
  out.psi = sn * sn * s.g;
  out.u_r = -(2 * cs * s.g + sn * s.g_t) / r2;
  out.u_theta = sn * s.g_r / r;
  out.du_r_dr = -(2 * cs * s.g_r + sn * s.g_rt) / r2 + 2 * (2 * cs * s.g + sn * s.g_t) / (r2 * r);
  out.du_r_dtheta = -(-2 * sn * s.g + 3 * cs * s.g_t + sn * s.g_tt) / r2;
  out.du_theta_dr = sn * (s.g_rr / r - s.g_r / r2);
  out.du_theta_dtheta = (cs * s.g_r + sn * s.g_rt) / r;
}

}  // namespace

ComputedFlow::ComputedFlow(NsSolution solution) : solution_(std::move(solution)) {
  figures_ = flow_figures(solution_);
  const int nr = solution_.grid.n_r, nt = solution_.grid.n_theta;
  const bool no_slip = solution_.surface == FlowSurface::immobile;
  auto build = [&](Field& fd, std::vector<double> values, bool zero_wall_slope) {
    fd.f = std::move(values);
    fd.fe.assign(fd.f.size(), 0), fd.ft = fd.fe, fd.fet = fd.fe;
    for (int j = 0; j < nt; ++j) line_derivative(&fd.f[j], &fd.fe[j], nr, nt, false);
    if (zero_wall_slope) std::fill(fd.fe.begin(), fd.fe.begin() + nt, 0.0);
    for (int i = 0; i < nr; ++i) {
      const std::size_t o = std::size_t(i) * nt;
      line_derivative(&fd.f[o], &fd.ft[o], nt, 1, true);
      line_derivative(&fd.fe[o], &fd.fet[o], nt, 1, true);
    }
  };
  // psi = 0 on the surface; without slip psi_eta = 0 there too (u_theta = 0 exactly).
  build(g_, divide_by_sine(solution_, solution_.psi, 2), no_slip);
  build(w_, divide_by_sine(solution_, solution_.omega, 1), false);
}

ComputedFlow::Sample ComputedFlow::sample(const Field& fd, double eta, double theta) const {
  const NsGrid& g = solution_.grid;
  const double pe = std::clamp(eta / g.deta(), 0.0, g.n_r - 1.0);
  const double pt = std::clamp(theta / solution_.dtheta(), 0.0, g.n_theta - 1.0);
  const int i = std::min(int(pe), g.n_r - 2), j = std::min(int(pt), g.n_theta - 2);
  const Hermite a(pe - i), b(pt - j);
  Sample s{0, 0, 0, 0, 0, 0};
  for (int ci = 0; ci < 2; ++ci)
    for (int cj = 0; cj < 2; ++cj) {
      const std::size_t k = std::size_t(i + ci) * g.n_theta + (j + cj);
      // the node's four values against the products of the two bases (or their derivatives)
      const double node[4] = {fd.f[k], fd.fe[k], fd.ft[k], fd.fet[k]};
      auto sum = [&](const double* A, const double* B) {
        const double a0 = A[2 * ci], a1 = A[2 * ci + 1], b0 = B[2 * cj], b1 = B[2 * cj + 1];
        return node[0] * a0 * b0 + node[1] * a1 * b0 + node[2] * a0 * b1 + node[3] * a1 * b1;
      };
      s.f += sum(a.v, b.v);
      s.fe += sum(a.d, b.v);
      s.ft += sum(a.v, b.d);
      s.fee += sum(a.dd, b.v);
      s.fet += sum(a.d, b.d);
      s.ftt += sum(a.v, b.dd);
    }
  const double he = g.deta(), ht = solution_.dtheta();  // per unit eta, theta
  s.fe /= he, s.ft /= ht, s.fee /= he * he, s.fet /= he * ht, s.ftt /= ht * ht;
  return s;
}

FlowLocal ComputedFlow::at(double r, double theta) const {
  const NsGrid& grid = solution_.grid;
  // the uniform stream: g = r^2 / 2, w = 0
  StreamSample st{0.5 * r * r, r, 0, 1, 0, 0};
  double w = 0;
  const double xi = std::log(std::max(r, 1.0)), xi_max = std::log(grid.r_max);
  if (xi < xi_max) {
    const double eta = grid.eta_of_r(std::max(r, 1.0));
    const Sample gs = sample(g_, eta, theta), ws = sample(w_, eta, theta);
    // d/dr = (1 / (xi' r)) d/deta, xi' = dxi/deta
    const double x1 = grid.dxi_deta(eta), x2 = grid.d2xi_deta2(), r2 = r * r;
    const double gs_r = gs.fe / x1 / r;
    const double gs_rr = gs.fee / (x1 * x1 * r2) - gs.fe * x2 / (x1 * x1 * x1 * r2) - gs.fe / (x1 * r2);
    const double gs_rt = gs.fet / (x1 * r);
    // C1 blend into the uniform stream over xi in [0.9, 1] xi_max: weight b(r)
    const double t_raw = (xi / xi_max - 0.9) / 0.1, t = std::clamp(t_raw, 0.0, 1.0);
    const double b = t * t * (3 - 2 * t), db = 6 * t * (1 - t) / (0.1 * xi_max * r);
    const double dt_dr = t_raw > 0 && t_raw < 1 ? 1 / (0.1 * xi_max * r) : 0;
    const double d2b = (6 - 12 * t) * dt_dr * dt_dr - db / r;
    const StreamSample u = st;  // the uniform stream's
    st.g = (1 - b) * gs.f + b * u.g;
    st.g_r = (1 - b) * gs_r + b * u.g_r + db * (u.g - gs.f);
    st.g_rr = (1 - b) * gs_rr + b * u.g_rr + 2 * db * (u.g_r - gs_r) + d2b * (u.g - gs.f);
    st.g_t = (1 - b) * gs.ft;
    st.g_rt = (1 - b) * gs_rt - db * gs.ft;
    st.g_tt = (1 - b) * gs.ftt;
    w = (1 - b) * ws.f;
  }
  FlowLocal out;
  velocity_from_stream(st, r, theta, out);
  out.vorticity_phi = std::sin(theta) * w;
  return out;
}

std::shared_ptr<const ComputedFlow> computed_flow(double reynolds, FlowSurface surface,
                                                  const std::filesystem::path& cache_dir,
                                                  const NsGrid& grid) {
  return std::make_shared<const ComputedFlow>(
      cached_navier_stokes(reynolds, surface, grid, cache_dir).solution);
}

}  // namespace bubbledem
