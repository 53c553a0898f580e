// bubbledem.config_defaults() and bubbledem.config(): the keys, and a resolved parameter set.
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/docs.hpp"

namespace bubbledem::python {
namespace {

using namespace pybind11::literals;

py::dict config_defaults() {
  const nlohmann::json values = params_to_json(Params{});
  py::dict out;
  for (const KeyDoc& d : config_documentation())
    out[py::str(d.key)] = py::dict("default"_a = to_python(values.at(d.key)), "unit"_a = d.unit,
                                   "allowed"_a = d.range, "meaning"_a = d.description);
  return out;
}

py::object config(const py::object& experiment, const py::object& shape,
                  std::optional<double> theta_deg, std::optional<double> x0_um,
                  std::optional<std::int64_t> posture, const py::object& settings) {
  RunInputs in = run_inputs(experiment, shape, theta_deg, x0_um, posture, settings);
  return to_python(params_to_json(resolve_run_inputs(in)));
}

}  // namespace

void bind_config(py::module_& m) {
  m.def("config_defaults", &config_defaults, docs::config_defaults);
  m.def("config", &config, "experiment"_a = py::none(), py::kw_only(), "shape"_a = py::none(),
        "theta_deg"_a = py::none(), "x0_um"_a = py::none(), "posture"_a = py::none(),
        "settings"_a = py::none(), docs::config);
}

}  // namespace bubbledem::python
