// bubbledem.simulate() and bubbledem.Run: one trajectory, its summary, columns and files.
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <numbers>

#include "bubbledem/io/run_writer.hpp"
#include "bubbledem/run/trajectory.hpp"
#include "python/bindings.hpp"
#include "python/columns.hpp"
#include "python/convert.hpp"
#include "python/docs.hpp"

namespace bubbledem::python {
namespace {

using namespace pybind11::literals;

struct Run {
  std::shared_ptr<const TrajectoryResult> result;
  py::object trajectory;  // made on first use
};

const py::object& trajectory_of(Run& r) {
  if (!r.trajectory) {
    r.trajectory = columns_dict(io::trajectory_columns(*r.result));
  }
  return r.trajectory;
}

std::string describe(const Run& run) {
  const TrajectoryResult& r = *run.result;
  char buf[256];
  std::snprintf(buf, sizeof buf, "<bubbledem.Run %s, theta %.1f deg, x0 %.2f um: %s (%s), %zu samples>",
                r.shape_name.c_str(), r.params.contact_angle_rad * 180 / std::numbers::pi,
                r.params.x0_m * 1e6, r.captured ? "captured" : "not captured",
                end_reason_name(r.end_reason), r.samples.size());
  return buf;
}

Run simulate(const py::object& experiment, const py::object& shape, std::optional<double> theta_deg,
             std::optional<double> x0_um, std::optional<std::int64_t> posture,
             const py::object& settings) {
  RunInputs in = run_inputs(experiment, shape, theta_deg, x0_um, posture, settings);
  py::gil_scoped_release free;
  const Params p = resolve_run_inputs(in);
  const Model m = compile(p, resolve_shape(p.shape, p.particle_diameter_m));
  return Run{std::make_shared<const TrajectoryResult>(run_trajectory(m, run_spec(p))), {}};
}

}  // namespace

py::object wrap_run(std::shared_ptr<const TrajectoryResult> result) {
  return py::cast(Run{std::move(result), {}});
}

void bind_run(py::module_& m) {
  py::class_<Run>(m, "Run", docs::run)
      .def_property_readonly(
          "summary", [](const Run& r) { return to_python(io::trajectory_summary(*r.result)); },
          docs::run_summary)
      .def_property_readonly("trajectory", &trajectory_of, docs::run_trajectory)
      .def("to_pandas",
           [](Run& r) {
             return py::module_::import("pandas").attr("DataFrame")(trajectory_of(r));
           },
           docs::run_to_pandas)
      .def("save",
           [](const Run& r, const py::object& dir) {
             const std::string path = path_of(dir);
             py::gil_scoped_release free;
             io::write_run(*r.result, path);
           },
           "dir"_a, docs::run_save)
      .def("__repr__", &describe);
  m.def("simulate", &simulate, "experiment"_a = py::none(), py::kw_only(), "shape"_a = py::none(),
        "theta_deg"_a = py::none(), "x0_um"_a = py::none(), "posture"_a = py::none(),
        "settings"_a = py::none(), docs::simulate);
}

}  // namespace bubbledem::python
