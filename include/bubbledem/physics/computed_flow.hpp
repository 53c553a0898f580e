#pragma once
// flow.model = "computed": the Navier-Stokes solution of navier_stokes.hpp as an
// AxisymmetricFlow (flow_field.hpp), interpolated C1-smoothly: bicubic Hermite in (eta, theta)
// on g = psi / sin^2(theta) and on w = omega / sin(theta), both even about the axis, so that
// psi = sin^2 g, u_r = -(2 cos g + sin g_theta) / r^2, u_theta = sin g_r / r, omega = sin w
// need no division by sin theta. u_r = 0 on r = 1 exactly, and u_theta = 0 there for an
// immobile surface. Between r_max^0.9 and r_max the field blends (C1 in ln r) into the uniform
// stream psi = r^2 sin^2 / 2, omega = 0, which it is beyond r_max. The velocity's derivatives
// (FlowLocal) are the interpolant's own, blend included. docs/flow_solver.md.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bubbledem/physics/flow_cache.hpp"
#include "bubbledem/physics/flow_field.hpp"
#include "bubbledem/physics/navier_stokes.hpp"

namespace bubbledem {

class ComputedFlow : public AxisymmetricFlow {
 public:
  explicit ComputedFlow(NsSolution solution);
  FlowLocal at(double r, double theta) const override;
  std::string name() const override { return "computed"; }
  const NsSolution& solution() const { return solution_; }
  const FlowFigures& figures() const { return figures_; }

 private:
  struct Field {  // node values and derivatives per grid step (eta, theta, both)
    std::vector<double> f, fe, ft, fet;
  };
  struct Sample {
    double f, fe, ft;     // value, d/deta, d/dtheta
    double fee, fet, ftt;  // the interpolant's second derivatives
  };
  Sample sample(const Field& field, double eta, double theta) const;

  NsSolution solution_;
  FlowFigures figures_;
  Field g_, w_;
};

// The flow at Re = 2 R_b U / nu (1 <= Re <= 400) past an immobile or mobile surface, solved
// on `grid` or read from `cache_dir` (flow_cache.hpp; an empty path: no cache). Throws
// InputError for a bad Re or grid, SimulationError when the solver does not converge.
// For make_flow(Params): computed_flow(re, surface, default_flow_cache_dir()).
std::shared_ptr<const ComputedFlow> computed_flow(double reynolds, FlowSurface surface,
                                                  const std::filesystem::path& cache_dir,
                                                  const NsGrid& grid = {});

}  // namespace bubbledem
