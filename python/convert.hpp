#pragma once
// Between Python and the library: JSON to Python objects, keyword arguments to RunInputs,
// and the library's errors to Python exceptions.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bubbledem/config.hpp"

namespace bubbledem::python {

namespace py = pybind11;

// null, bool, int, float, str, list, dict (in the JSON object's key order, as the files are).
py::object to_python(const nlohmann::json& j);

// A path argument: str or os.PathLike; None gives "".
std::string path_of(const py::object& o);

// The keywords every run takes, in the command line's order of application: the experiment
// file, the shortcuts, then `settings` (a mapping of config keys to bool, int, float, str or
// a list of them, nested for swarm.positions_um; TypeError for another type).
RunInputs run_inputs(const py::object& experiment, const py::object& shape,
                     std::optional<double> theta_deg, std::optional<double> x0_um,
                     std::optional<std::int64_t> posture, const py::object& settings);

// InputError -> ValueError with the command line's message; SimulationError -> RuntimeError.
void register_errors(py::module_& m);

}  // namespace bubbledem::python
