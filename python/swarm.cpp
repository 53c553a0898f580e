// bubbledem.swarm() and bubbledem.Swarm: many particles against the bubble (docs/swarm.md).
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>

#include "bubbledem/io/swarm_writer.hpp"
#include "bubbledem/run/swarm.hpp"
#include "python/bindings.hpp"
#include "python/callback.hpp"
#include "python/columns.hpp"
#include "python/convert.hpp"
#include "python/docs.hpp"

namespace bubbledem::python {
namespace {

using namespace pybind11::literals;

struct Swarm {
  std::shared_ptr<const SwarmResult> result;
  py::object series, particles;  // made on first use
};

Swarm swarm(const py::object& experiment, const py::object& settings, const py::object& progress) {
  const RunInputs in = run_inputs(experiment, py::none(), {}, {}, {}, settings);
  auto callback = std::make_shared<Callback>(progress);
  SwarmProgressFn on_progress;
  if (!progress.is_none())
    on_progress = [callback](double t_s, int captured, int active) { (*callback)(t_s, captured, active); };
  std::shared_ptr<const SwarmResult> r;
  callback->run_without_gil([&] {
    const SwarmExperiment x = load_swarm_experiment(in.experiment, {}, in.settings);
    r = std::make_shared<const SwarmResult>(run_swarm(x.base, x.swarm, on_progress));
  });
  return Swarm{std::move(r), {}, {}};
}

const py::object& series_of(Swarm& s) {
  if (!s.series) s.series = columns_dict(io::swarm_series_columns(*s.result));
  return s.series;
}

// Every particle as a Run sharing the swarm's result (a list made once).
const py::object& particles_of(Swarm& s) {
  if (!s.particles) {
    py::list runs;
    for (const SwarmParticle& p : s.result->particles)
      runs.append(wrap_run(std::shared_ptr<const TrajectoryResult>(s.result, &p.result)));
    s.particles = std::move(runs);
  }
  return s.particles;
}

void save(const Swarm& s, const py::object& dir, bool vtk, double vtk_interval_ms) {
  const std::string path = path_of(dir);
  if (!(vtk_interval_ms > 0)) throw py::value_error("vtk_interval_ms: must be positive");
  py::gil_scoped_release free;
  io::write_swarm(*s.result, path);
  if (vtk) io::write_swarm_vtk(*s.result, path + "/vtk", vtk_interval_ms * 1e-3);
}

std::string describe(const Swarm& s) {
  const SwarmResult& r = *s.result;
  char buf[256];
  std::snprintf(buf, sizeof buf, "<bubbledem.Swarm of %zu: %d captured, coverage %.4f at t = %.4f s, %ld steps>",
                r.particles.size(), r.captured(), r.coverage_fraction(),
                r.series.empty() ? 0.0 : r.series.back().t_s, r.steps);
  return buf;
}

}  // namespace

void bind_swarm(py::module_& m) {
  py::class_<Swarm>(m, "Swarm", docs::swarm_class)
      .def_property_readonly(
          "summary", [](const Swarm& s) { return to_python(io::swarm_summary(*s.result)); },
          docs::swarm_summary)
      .def_property_readonly("series", &series_of, docs::swarm_series)
      .def_property_readonly("particles", &particles_of, docs::swarm_particles)
      .def("save", &save, "dir"_a, py::kw_only(), "vtk"_a = false, "vtk_interval_ms"_a = 1.0,
           docs::swarm_save)
      .def("__repr__", &describe);
  m.def("swarm", &swarm, "experiment"_a, py::kw_only(), "settings"_a = py::none(),
        "progress"_a = py::none(), docs::swarm);
}

}  // namespace bubbledem::python
