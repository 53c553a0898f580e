// `bubbledem resistance`: the 6x6 Stokes resistance matrix of the particle beside the fixed
// bubble, at given gaps, and in free space (docs/hydrodynamics.md). The sphere exactly (or by
// the Stokeslet solver, --stokeslets); a polyhedron by the regularized Stokeslet solver beside
// the no-slip plane (--plane) and in free space.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "bubbledem/base/files.hpp"
#include "bubbledem/config.hpp"
#include "bubbledem/error.hpp"
#include "bubbledem/physics/model.hpp"
#include "bubbledem/physics/sphere_resistance.hpp"
#include "bubbledem/physics/stokeslet_resistance.hpp"
#include "bubbledem/shape.hpp"

namespace bubbledem::app {
namespace {

struct ResistanceCli {
  std::string shape;
  std::optional<int> posture;
  std::vector<std::string> settings;
  std::vector<double> gaps_um;
  std::string out;
  bool plane = false;
  bool json = false;
  bool stokeslets = false;  // the sphere by the solver too
  bool no_extrapolation = false;
  int points = StokesletSettings{}.points;
  double epsilon_factor = StokesletSettings{}.epsilon_factor;
};

struct Case {
  double gap_um = 0;
  SphereResistance r;
  Matrix6d m;
  int points = 0, coarse_points = 0;  // the solver's; 0 for the exact series
  double seconds = 0;
};

// What the command computes for these inputs.
struct Problem {
  Params p;
  Shape shape;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  bool solver = false;  // the regularized Stokeslets, not the exact series
  double radius() const { return shape.equivalent_radius_m; }
};

const char* surface_name(BubbleSurface s) { return s == BubbleSurface::mobile ? "mobile" : "immobile"; }

// A length in micrometres as given (100, not 99.99999999999999 from 1e-4 m * 1e6).
double um(double metres) { return std::stod(fmt::format("{:.12g}", metres * 1e6)); }

nlohmann::json rows_of(const Matrix6d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 6; ++j) row.push_back(m(i, j) + 0.0);  // + 0.0: no "-0.0"
    rows.push_back(row);
  }
  return rows;
}

// The particle's parameters and shape, refusing what is not built: a finite mobile bubble for
// the sphere; a finite bubble or a mobile one for the Stokeslet solver.
Problem resolve(const ResistanceCli& cli) {
  RunInputs in{"", cli.shape, std::nullopt, std::nullopt, std::nullopt, cli.settings, {}};
  if (cli.posture) in.posture = *cli.posture;
  Problem pr;
  pr.p = resolve_run_inputs(in);
  const Params& p = pr.p;
  pr.shape = resolve_shape(p.shape, p.particle_diameter_m);
  pr.orientation = release_orientation(p, pr.shape);
  pr.solver = !pr.shape.is_sphere || cli.stokeslets;
  if (pr.solver && !cli.plane)
    throw InputError(fmt::format(
        "resistance: shape \"{}\" beside a bubble of finite radius (R_b = {:g} um) needs the regularized "
        "image system of a sphere, which is not built; the Stokeslet solver has the no-slip plane: add "
        "--plane (R_b -> infinity)", p.shape, p.bubble_radius_m * 1e6));
  if (pr.solver && p.bubble_surface == BubbleSurface::mobile)
    throw InputError(fmt::format(
        "resistance: shape \"{}\" with bubble.surface = \"mobile\": the Stokeslet solver's image system "
        "of a shear-free plane is not built, only the no-slip plane's", p.shape));
  if (p.bubble_surface == BubbleSurface::mobile && !cli.plane)
    throw InputError(fmt::format(
        "resistance: bubble.surface = \"mobile\" with a bubble of finite radius (R_b/a = {:g}) is "
        "not built: no exact solution for a rigid sphere beside a shear-free sphere in all six "
        "directions is implemented; --plane gives the exact mobile plane (R_b -> infinity)",
        p.bubble_radius_m / (p.particle_diameter_m / 2)));
  return pr;
}

// The sphere functions of a matrix with n = +z, for a particle of volume-equivalent radius a:
// the sphere's own for a sphere, their tangent-plane averages for any other shape.
SphereResistance functions_of(const Matrix6d& m, double a, double mu) {
  const double t = 6 * M_PI * mu * a, c = 4 * M_PI * mu * a * a, r = 8 * M_PI * mu * a * a * a;
  SphereResistance s;
  s.xa = m(2, 2) / t;
  s.ya = (m(0, 0) + m(1, 1)) / (2 * t);
  s.yb = (m(1, 3) - m(0, 4)) / (2 * c);
  s.xc = m(5, 5) / r;
  s.yc = (m(3, 3) + m(4, 4)) / (2 * r);
  return s;
}

// The centre of mass at gap h above the plane z = 0: the hull's lowest vertex (the sphere's
// lowest point) at z = h.
Eigen::Vector3d centre_at_gap(const Problem& pr, double gap_m) {
  if (pr.shape.is_sphere) return {0, 0, pr.radius() + gap_m};
  double lowest = INFINITY;
  for (const auto& v : pr.shape.vertices_m) lowest = std::min(lowest, (pr.orientation * v).z());
  return {0, 0, gap_m - lowest};
}

Case solve_case(const ResistanceCli& cli, const Problem& pr, std::optional<double> gap_um) {
  StokesletSettings st;
  st.points = cli.points;
  st.extrapolate = !cli.no_extrapolation;
  st.epsilon_factor = cli.epsilon_factor;
  st.max_points = std::max(st.max_points, cli.points);
  const Eigen::Vector3d centre = gap_um ? centre_at_gap(pr, *gap_um * 1e-6) : Eigen::Vector3d::Zero();
  const std::optional<PlaneWall> wall = gap_um ? std::optional<PlaneWall>(PlaneWall{0}) : std::nullopt;
  ParticleResistance r;
  try {
    r = particle_resistance(pr.shape, pr.orientation, centre, pr.p.viscosity_Pa_s, st, wall);
  } catch (const InputError& e) {
    throw InputError(fmt::format("resistance: shape \"{}\" at --gap-um {:g}: {} (the wall's grading resolves "
                                 "the gap; a flat face near the wall needs about (its size / gap)^2 points)",
                                 pr.p.shape, gap_um.value_or(0), e.what()));
  }
  Case c;
  c.gap_um = gap_um.value_or(0);
  c.m = r.matrix;
  c.r = functions_of(r.matrix, pr.radius(), pr.p.viscosity_Pa_s);
  c.r.method = "regularized Stokeslets (Cortez 2001; Cortez, Fauci & Medovikov 2005)" +
               std::string(wall ? ", no-slip plane by Ainley et al. (2008)" : ", free space") +
               (cli.no_extrapolation ? ", at spacing s" : ", Richardson-extrapolated from spacings s and 2 s");
  c.points = r.fine.points;
  c.coarse_points = r.coarse ? r.coarse->points : 0;
  c.seconds = r.fine.seconds + (r.coarse ? r.coarse->seconds : 0);
  return c;
}

std::vector<Case> compute(const ResistanceCli& cli, const Problem& pr) {
  const double a = pr.radius();
  const double ratio = cli.plane ? INFINITY : pr.p.bubble_radius_m / a;
  std::vector<Case> cases;
  for (double g : cli.gaps_um) {
    if (pr.solver) {
      cases.push_back(solve_case(cli, pr, g));
      continue;
    }
    Case c;
    c.gap_um = g;
    c.r = sphere_wall_resistance(g * 1e-6 / a, ratio, pr.p.bubble_surface);
    c.m = resistance_matrix(c.r, a, pr.p.viscosity_Pa_s, Eigen::Vector3d::UnitZ());
    cases.push_back(c);
  }
  return cases;
}

// Free space: the exact matrix for the sphere, the solver's otherwise.
Case free_space(const ResistanceCli& cli, const Problem& pr) {
  if (pr.solver) return solve_case(cli, pr, std::nullopt);
  Case c;
  c.m = free_space_resistance_matrix(pr.radius(), pr.p.viscosity_Pa_s);
  return c;
}

nlohmann::json case_json(const Case& c, double a) {
  nlohmann::json j = {{"gap_um", c.gap_um}, {"gap_over_radius", c.gap_um * 1e-6 / a}, {"xa", c.r.xa},
                      {"ya", c.r.ya}, {"yb", c.r.yb}, {"xc", c.r.xc}, {"yc", c.r.yc},
                      {"method", c.r.method}, {"series_bound", c.r.series_bound},
                      {"matrix", rows_of(c.m)}};
  if (c.points > 0) {
    j["points"] = c.points;
    j["coarse_points"] = c.coarse_points;
    j["seconds"] = c.seconds;
  }
  return j;
}

nlohmann::json solver_json(const ResistanceCli& cli, const Case& free) {
  const StokesletSettings st;
  return {{"method", "regularized Stokeslets, blob 15 eps^4 / (8 pi (r^2 + eps^2)^(7/2)); the no-slip "
                     "plane by its regularized image system; R = 2 R(s) - R(2 s)"},
          {"points_setting", cli.points},
          {"extrapolated", !cli.no_extrapolation},
          {"epsilon_factor", cli.epsilon_factor},
          {"grading", st.grading},
          {"free_space_points", free.points},
          {"free_space_seconds", free.seconds}};
}

nlohmann::json report_json(const ResistanceCli& cli, const Problem& pr, const std::vector<Case>& cases,
                           const Case& free) {
  const Params& p = pr.p;
  const double a = pr.radius();
  nlohmann::json gaps = nlohmann::json::array();
  for (const Case& c : cases) gaps.push_back(case_json(c, a));
  nlohmann::json j = {
      {"shape", p.shape},
      {"diameter_um", um(p.particle_diameter_m)},
      {"bubble_radius_um", cli.plane ? nlohmann::json(nullptr) : nlohmann::json(um(p.bubble_radius_m))},
      {"bubble", cli.plane ? "plane (R_b -> infinity)" : "sphere"},
      {"bubble_surface", surface_name(p.bubble_surface)},
      {"viscosity_Pa_s", p.viscosity_Pa_s},
      {"frame", "n = +z, from the bubble's centre to the particle's; rows and columns "
                "(U_x, U_y, U_z, Omega_x, Omega_y, Omega_z); (F, T) = -R (U, Omega), T about "
                "the particle's centre of mass; the gap is the particle's smallest distance to the bubble"},
      {"units", {{"translation", "N s/m"}, {"coupling", "N s"}, {"rotation", "N m s"}}},
      {"functions", "F = -6 pi mu a [xa nn + ya (I - nn)] U + 4 pi mu a^2 yb (Omega x n), "
                    "T = -8 pi mu a^3 [xc nn + yc (I - nn)] Omega + 4 pi mu a^2 yb (n x U); a the "
                    "volume-equivalent radius; for a non-sphere ya, yb, yc are tangent-plane averages"},
      {"free_space", rows_of(free.m)},
      {"gaps", gaps}};
  if (pr.solver) {
    const Eigen::Quaterniond& q = pr.orientation;
    j["orientation_quat"] = {q.w(), q.x(), q.y(), q.z()};
    j["solver"] = solver_json(cli, free);
  }
  return j;
}

std::string csv_of(const Problem& pr, const std::vector<Case>& cases) {
  std::string s = "gap_um,gap_over_radius,xa,ya,yb,xc,yc\n";
  for (const Case& c : cases)
    s += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", c.gap_um,
                     c.gap_um * 1e-6 / pr.radius(), c.r.xa, c.r.ya, c.r.yb, c.r.xc, c.r.yc);
  return s;
}

void print_table(const ResistanceCli& cli, const Problem& pr, const std::vector<Case>& cases, const Case& free) {
  const Params& p = pr.p;
  std::printf("%s d = %g um, %s %s%s, mu = %g Pa s\n", p.shape.c_str(), p.particle_diameter_m * 1e6,
              surface_name(p.bubble_surface), cli.plane ? "plane" : "bubble",
              cli.plane ? "" : fmt::format(" R_b = {:g} um", p.bubble_radius_m * 1e6).c_str(), p.viscosity_Pa_s);
  std::printf("F/(6 pi mu a U): xa normal, ya sliding; yb coupling over 4 pi mu a^2; "
              "T/(8 pi mu a^3 Omega): xc about n, yc tangential\n");
  if (pr.solver) {
    const SphereResistance f = functions_of(free.m, pr.radius(), p.viscosity_Pa_s);
    std::printf("regularized Stokeslets; free space (N = %d): xa %.6g ya %.6g xc %.6g yc %.6g\n", free.points,
                f.xa, f.ya, f.xc, f.yc);
  }
  std::printf("%12s %12s %12s %12s %12s %12s %12s%s\n", "gap_um", "h/a", "xa", "ya", "yb", "xc", "yc",
              pr.solver ? "            N" : "");
  for (const Case& c : cases)
    std::printf("%12.6g %12.6g %12.6g %12.6g %12.6g %12.6g %12.6g%s\n", c.gap_um, c.gap_um * 1e-6 / pr.radius(),
                c.r.xa, c.r.ya, c.r.yb, c.r.xc, c.r.yc,
                pr.solver ? fmt::format(" {:12d}", c.points).c_str() : "");
  std::printf("wrote %s/resistance.json and %s/resistance.csv\n", cli.out.c_str(), cli.out.c_str());
}

void run(const ResistanceCli& cli) {
  const Problem pr = resolve(cli);
  const std::vector<Case> cases = compute(cli, pr);  // every number before the first file
  const Case free = free_space(cli, pr);
  const nlohmann::json report = report_json(cli, pr, cases, free);
  io::ensure_directory(cli.out);
  io::write_file_atomic(cli.out + "/resistance.json", report.dump(2) + "\n");
  io::write_file_atomic(cli.out + "/resistance.csv", csv_of(pr, cases));
  if (cli.json)
    std::cout << report.dump(2) << "\n";
  else
    print_table(cli, pr, cases, free);
}

}  // namespace

void register_resistance_command(CLI::App& app) {
  auto cli = std::make_shared<ResistanceCli>();
  auto* cmd = app.add_subcommand(
      "resistance",
      "The 6x6 Stokes resistance matrix of the particle beside the fixed bubble at each gap, and "
      "in free space, at its centre of mass (docs/hydrodynamics.md): the sphere, exact at every "
      "gap (Brenner 1961, O'Neill 1964, Dean & O'Neill 1963, Jeffery 1915, Stimson & Jeffery "
      "1926, Jeffrey & Onishi 1984); any other shape (a mesh's convex hull) by regularized "
      "Stokeslets (Cortez 2001, 2005) beside the no-slip plane (Ainley et al. 2008; --plane) and "
      "in free space. Writes DIR/resistance.json (the matrices, N s/m, N s, N m s) and "
      "DIR/resistance.csv (the dimensionless functions), atomically, nothing on an error.");
  cmd->add_option("shape", cli->shape, "sphere, a shipped mesh name (cube, irregular-a, ...) or a mesh "
                                       "path; a non-sphere needs --plane")
      ->required();
  cmd->add_option("--gap-um", cli->gaps_um, "surface-to-surface gaps h, in micrometres (one or more)")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--posture", cli->posture, "release posture index 0..11 (release.posture; a "
                                             "sphere has none to choose)");
  cmd->add_option("--set", cli->settings, "override any key: --set key=value (repeatable), e.g. "
                                          "particle.diameter_um, bubble.radius_um, "
                                          "liquid.viscosity_Pa_s, bubble.surface, "
                                          "release.orientation_quat");
  cmd->add_flag("--plane", cli->plane, "the bubble as a plane (R_b -> infinity), no-slip or, with "
                                       "bubble.surface = \"mobile\", shear-free");
  cmd->add_option("--points", cli->points, "the Stokeslet solver's quadrature points on the particle in "
                                           "free space (the wall's grading adds more; default 500)")
      ->check(CLI::Range(12, 4000));
  cmd->add_flag("--stokeslets", cli->stokeslets, "the sphere by the Stokeslet solver too (with --plane), "
                                                 "to compare with the exact series");
  cmd->add_option("--epsilon-factor", cli->epsilon_factor, "the Stokeslet solver's regularisation: eps = "
                                                           "this times sqrt(a point's area) (default 0.6)")
      ->check(CLI::Range(0.05, 2.0));
  cmd->add_flag("--no-extrapolation", cli->no_extrapolation, "the Stokeslet solver's answer at the "
                                                             "settings' spacing alone, not 2 R(s) - R(2 s)");
  cmd->add_flag("--json", cli->json, "print the report (resistance.json) instead of the table");
  cmd->add_option("--out", cli->out, "output directory")->required();
  cmd->callback([cli] { run(*cli); });
}

}  // namespace bubbledem::app
