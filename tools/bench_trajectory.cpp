// Benchmark (issue 2): steps and wall time of one trajectory in adaptive and fixed stepping,
// for the sphere and a polyhedron at theta = 55.4 deg near the critical offset, and the cost
// per step against the bare Bullet GJK distance query.
//   build/bench_trajectory [--x0-um X] [--shape NAME]... [--set key=value]... [--no-fixed]
// --set applies config keys to every run (e.g. film.model=surface); --no-fixed skips the
// paper's fixed 1e-7 s step (slow under the surface film model).
// Defaults: the sphere at 330 um and irregular-e (posture 0) at 315 um, both just inside
// their critical offsets (captured), where the film stage is longest.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bubbledem/config.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "physics/gap_query.hpp"

using namespace bubbledem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Mean wall time of one GapQuery at poses sweeping over the bubble's upper surface.
double bare_query_seconds(const Shape& shape) {
  auto collision = make_collision_shape(shape);
  GapQuery query(*collision, 500e-6);
  const int n = 200000;
  double sink = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    double phi = 0.8 * i / n, spin = 1e-4 * i;
    btVector3 x(560e-6 * std::sin(phi), 0, 560e-6 * std::cos(phi));
    sink += query(btTransform(btQuaternion(btVector3(0, 1, 0), spin), x)).h_m;
  }
  double per = seconds_since(t0) / n;
  if (sink == 42) std::printf(" ");
  return per;
}

void bench(const std::string& name, double x0_um, const std::vector<std::string>& sets,
           bool fixed) {
  Shape shape = resolve_shape(name, 100e-6);
  Params p;
  p.shape = name;
  p.x0_m = x0_um * 1e-6;
  for (const auto& s : sets) apply_setting(p, s);
  TrajectoryResult a = run_trajectory(p, shape);
  double q = bare_query_seconds(shape);
  const std::string film_model = setting_text(p, "film.model");
  const char* film = film_model.c_str();
  auto show = [&](const char* mode, const TrajectoryResult& r) {
    double per_step = r.wall_time_s / r.steps;
    std::printf("%-12s %-8s %-8s %9.1f %10ld %10.3f %11.3f %8.2f %10.3f %10.3f\n", name.c_str(),
                film, mode, x0_um, r.steps, r.wall_time_s, per_step * 1e6, per_step / q,
                r.collision_angle_deg().value_or(NAN), r.induction_time_s().value_or(NAN) * 1e3);
  };
  show("adaptive", a);
  if (!fixed) {
    std::printf("\n");
    return;
  }
  p.mode = StepMode::fixed;
  TrajectoryResult f = run_trajectory(p, shape);
  show("fixed", f);
  std::printf("%-12s bare GJK query %.3f us; fixed/adaptive steps %.0fx; dphi %.4f deg; "
              "dtau %.3f %%\n\n",
              name.c_str(), q * 1e6, double(f.steps) / a.steps,
              *a.collision_angle_deg() - *f.collision_angle_deg(),
              100 * (*a.induction_time_s() / *f.induction_time_s() - 1));
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> shapes, sets;
  double x0_um = 0;
  bool fixed = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--x0-um") && i + 1 < argc) {
      x0_um = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--shape") && i + 1 < argc) {
      shapes.push_back(argv[++i]);
    } else if (!std::strcmp(argv[i], "--set") && i + 1 < argc) {
      sets.push_back(argv[++i]);
    } else if (!std::strcmp(argv[i], "--no-fixed")) {
      fixed = false;
    } else {
      std::printf("usage: bench_trajectory [--x0-um X] [--shape NAME]... [--set key=value]... "
                  "[--no-fixed]\n");
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  bool defaults = shapes.empty();
  if (defaults) shapes = {"sphere", "irregular-e"};
  std::printf("%-12s %-8s %-8s %9s %10s %10s %11s %8s %10s %10s\n", "shape", "film", "mode",
              "x0_um", "steps",
              "wall_s", "us_per_step", "x_query", "phi_deg", "tau_ms");
  for (const auto& s : shapes)
    bench(s, x0_um > 0 ? x0_um : (s == "sphere" || !defaults ? 330 : 315), sets, fixed);
}
