// The analytic flows past the bubble and the liquid's motion in world coordinates
// (flow_fields.hpp, docs/flow.md).
#include "bubbledem/physics/flow_fields.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "bubbledem/error.hpp"
#include "bubbledem/physics/computed_flow.hpp"
#include "physics/forces.hpp"

namespace bubbledem {

double AnalyticFlow::f(double r) const {
  switch (kind_) {
    case Kind::stokes: return r * r - 1.5 * r + 0.5 / r;
    case Kind::hadamard: return r * r - r;
    case Kind::potential: return r * r - 1 / r;
  }
  return 0;
}

double AnalyticFlow::df(double r) const {
  switch (kind_) {
    case Kind::stokes: return 2 * r - 1.5 - 0.5 / (r * r);
    case Kind::hadamard: return 2 * r - 1;
    case Kind::potential: return 2 * r + 1 / (r * r);
  }
  return 0;
}

double AnalyticFlow::d2f(double r) const {
  switch (kind_) {
    case Kind::stokes: return 2 + 1 / (r * r * r);
    case Kind::hadamard: return 2;
    case Kind::potential: return 2 - 2 / (r * r * r);
  }
  return 0;
}

FlowLocal AnalyticFlow::at(double r, double theta) const {
  const double s = std::sin(theta), c = std::cos(theta), fr = f(r);
  FlowLocal out;
  out.psi = 0.5 * s * s * fr;
  out.u_r = -c * fr / (r * r);
  out.u_theta = s * df(r) / (2 * r);
  out.vorticity_phi = s / (2 * r) * (d2f(r) - 2 * fr / (r * r));
  out.du_r_dr = -c * (df(r) / (r * r) - 2 * fr / (r * r * r));
  out.du_r_dtheta = s * fr / (r * r);
  out.du_theta_dr = s * (d2f(r) / (2 * r) - df(r) / (2 * r * r));
  out.du_theta_dtheta = c * df(r) / (2 * r);
  return out;
}

std::string AnalyticFlow::name() const {
  switch (kind_) {
    case Kind::stokes: return "stokes";
    case Kind::hadamard: return "hadamard";
    case Kind::potential: return "potential";
  }
  return "";
}

namespace {

// The bubble Reynolds number 2 R_b U / nu that flow.model = "computed" solves for; throws
// InputError outside the solver's range.
double computed_reynolds(const Params& p) {
  const double U = rise_velocity_m_s(p);
  const double re = 2 * p.bubble_radius_m * U * p.liquid_density_kg_m3 / p.viscosity_Pa_s;
  if (!(re >= kNsMinReynolds && re <= kNsMaxReynolds))
    throw InputError(InputSource{"", 0, "flow.model"},
                     fmt::format("\"computed\" solves the flow for a bubble Reynolds number "
                                 "2 R_b U / nu in [{:g}, {:g}]; this bubble's is {:g} (R_b = {:g} "
                                 "um, U = {:g} mm/s): use \"stokes\"/\"hadamard\" below, "
                                 "\"potential\" above",
                                 kNsMinReynolds, kNsMaxReynolds, re, p.bubble_radius_m * 1e6, U * 1e3));
  return re;
}

// flow.model = "computed": the Navier-Stokes flow at this bubble's Reynolds number, from the
// cache (BUBBLEDEM_FLOW_CACHE, else $XDG_CACHE_HOME/bubbledem/flow) or solved (seconds).
std::shared_ptr<const AxisymmetricFlow> computed_flow_of(const Params& p) {
  const FlowSurface surface =
      p.bubble_surface == BubbleSurface::mobile ? FlowSurface::mobile : FlowSurface::immobile;
  return computed_flow(computed_reynolds(p), surface, default_flow_cache_dir());
}

}  // namespace

std::shared_ptr<const AxisymmetricFlow> make_flow(const Params& p) {
  using K = AnalyticFlow::Kind;
  switch (p.flow_model) {
    case FlowModel::quiescent: return nullptr;
    case FlowModel::stokes: return std::make_shared<const AnalyticFlow>(K::stokes);
    case FlowModel::hadamard: return std::make_shared<const AnalyticFlow>(K::hadamard);
    case FlowModel::potential: return std::make_shared<const AnalyticFlow>(K::potential);
    case FlowModel::computed: return computed_flow_of(p);
  }
  return nullptr;
}

void check_flow(const Params& p) {
  if (p.flow_model == FlowModel::computed) computed_reynolds(p);
  else if (p.flow_model != FlowModel::quiescent) rise_velocity_m_s(p);
}

double drag_coefficient(BubbleSurface surface, double Re) {
  if (surface == BubbleSurface::immobile)  // Schiller & Naumann (1933), Re < 1000
    return Re < 1000 ? 24 / Re * (1 + 0.15 * std::pow(Re, 0.687)) : 0.44;
  // Mei, Klausner & Lawrence (1994), a clean spherical bubble at any Re.
  return 16 / Re * (1 + 1 / (8 / Re + 0.5 * (1 + 3.315 / std::sqrt(Re))));
}

double terminal_rise_velocity_m_s(const Params& p) {
  const double R = p.bubble_radius_m, rho = p.liquid_density_kg_m3, nu = p.viscosity_Pa_s / rho;
  if (!(p.gravity_m_s2 > 0))
    throw InputError(InputSource{"", 0, "bubble.rise_velocity_mm_s"},
                     "\"terminal\" needs gravity (liquid.gravity_m_s2 > 0); give a velocity");
  const double buoyancy = rho * p.gravity_m_s2 * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  auto excess_drag = [&](double U) {
    return 0.5 * rho * U * U * drag_coefficient(p.bubble_surface, 2 * R * U / nu) *
               std::numbers::pi * R * R - buoyancy;
  };
  // The drag grows monotonically with U for both laws: bisect [0, 100 m/s] in log space.
  double lo = 1e-12, hi = 100;
  for (int i = 0; i < 200 && hi / lo > 1 + 1e-13; ++i) {
    double mid = std::sqrt(lo * hi);
    (excess_drag(mid) < 0 ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

double rise_velocity_m_s(const Params& p) {
  return p.rise_velocity_m_s ? *p.rise_velocity_m_s : terminal_rise_velocity_m_s(p);
}

double settling_speed_m_s(const Params& p, const Derived& d) {
  if (!p.on(Force::drag)) return 0;
  const double g = p.gravity_m_s2;
  double weight = 0;
  if (p.on(Force::gravity)) weight -= forces::gravity_z_N(d.R, p.particle_density_kg_m3, g);
  if (p.on(Force::buoyancy)) weight -= forces::buoyancy_z_N(d.R, p.liquid_density_kg_m3, g, 0);
  return weight / forces::stokes_drag_coefficient_N_s_m(p.viscosity_Pa_s, d.R);
}

LiquidMotion liquid_motion(const AxisymmetricFlow& flow, double U, double R_b,
                           const Eigen::Vector3d& x) {
  const double d = x.norm(), rho = std::hypot(x.x(), x.y());
  const double theta = std::atan2(rho, x.z());
  const FlowLocal l = flow.at(d / R_b, theta);
  const Eigen::Vector3d e_r = x / d;
  const Eigen::Vector3d e_rho = rho > 0 ? Eigen::Vector3d(x.x() / rho, x.y() / rho, 0)
                                        : Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d e_theta = std::cos(theta) * e_rho - std::sin(theta) * Eigen::Vector3d::UnitZ();
  LiquidMotion m;
  m.velocity_m_s = U * (l.u_r * e_r + l.u_theta * e_theta);
  m.spin_rad_s = 0.5 * U / R_b * l.vorticity_phi * e_r.cross(e_theta);
  m.psi_m3_s = U * R_b * R_b * l.psi;
  const FlowAcceleration acc = convective_acceleration(l, d / R_b);
  m.acceleration_m_s2 = U * U / R_b * (acc.a_r * e_r + acc.a_theta * e_theta);
  return m;
}

}  // namespace bubbledem
