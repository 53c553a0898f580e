// bubbledem.efficiency(): the collision, attachment and collection efficiencies (docs/flow.md).
#include <pybind11/stl.h>

#include <memory>

#include "bubbledem/run/efficiency.hpp"
#include "bubbledem/run/efficiency_json.hpp"
#include "python/bindings.hpp"
#include "python/callback.hpp"
#include "python/convert.hpp"
#include "python/docs.hpp"

namespace bubbledem::python {
namespace {

using namespace pybind11::literals;

py::object efficiency(const py::object& experiment, const py::object& shape,
                      std::optional<double> theta_deg, std::optional<std::int64_t> posture,
                      const py::object& settings, const py::object& progress) {
  const RunInputs in = run_inputs(experiment, shape, theta_deg, std::nullopt, posture, settings);
  auto callback = std::make_shared<Callback>(progress);
  EfficiencyProgress on_progress;
  if (!progress.is_none())
    on_progress = [callback](const std::string& phase, int i, int n) { (*callback)(phase, i, n); };
  nlohmann::json j;
  callback->run_without_gil([&] {
    const Params p = resolve_run_inputs(in);
    const Shape s = resolve_shape(p.shape, p.particle_diameter_m);
    const Model m = compile(p, s);
    j = efficiency_json(find_efficiency(m, on_progress), m.params, s);
  });
  return to_python(j);
}

}  // namespace

void bind_efficiency(py::module_& m) {
  m.def("efficiency", &efficiency, "experiment"_a = py::none(), py::kw_only(),
        "shape"_a = py::none(), "theta_deg"_a = py::none(), "posture"_a = py::none(),
        "settings"_a = py::none(), "progress"_a = py::none(), docs::efficiency);
}

}  // namespace bubbledem::python
