#include "python/convert.hpp"

#include <memory>

#include "bubbledem/error.hpp"

namespace bubbledem::python {
namespace {

enum class Scalar { none, boolean, integer, real, text };

Scalar scalar_kind(const py::handle& v) {
  PyObject* o = v.ptr();
  if (PyBool_Check(o)) return Scalar::boolean;
  if (PyLong_Check(o) || (!PyFloat_Check(o) && PyIndex_Check(o))) return Scalar::integer;
  if (PyFloat_Check(o) || (!PyUnicode_Check(o) && py::hasattr(v, "__float__"))) return Scalar::real;
  if (PyUnicode_Check(o)) return Scalar::text;
  return Scalar::none;
}

std::shared_ptr<const toml::node> scalar_node(Scalar kind, const py::handle& v) {
  switch (kind) {
    case Scalar::boolean: return std::make_shared<toml::value<bool>>(v.cast<bool>());
    case Scalar::integer: return std::make_shared<toml::value<std::int64_t>>(v.cast<std::int64_t>());
    case Scalar::real: return std::make_shared<toml::value<double>>(v.cast<double>());
    case Scalar::text: return std::make_shared<toml::value<std::string>>(v.cast<std::string>());
    default: return nullptr;
  }
}

bool is_sequence(const py::handle& v) { return py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v); }

// A list of scalars, or of such lists, as a TOML array (release.orientation_quat,
// swarm.positions_um); null if another item.
std::shared_ptr<toml::array> array_node(const py::handle& v) {
  auto a = std::make_shared<toml::array>();
  for (const auto& x : v) {
    if (is_sequence(x)) {
      auto inner = array_node(x);
      if (!inner) return nullptr;
      a->push_back(std::move(*inner));
      continue;
    }
    switch (scalar_kind(x)) {
      case Scalar::boolean: a->push_back(x.cast<bool>()); break;
      case Scalar::integer: a->push_back(x.cast<std::int64_t>()); break;
      case Scalar::real: a->push_back(x.cast<double>()); break;
      case Scalar::text: a->push_back(x.cast<std::string>()); break;
      default: return nullptr;
    }
  }
  return a;
}

// A setting's value as a TOML node, the form an experiment file gives the library.
std::shared_ptr<const toml::node> setting_node(const std::string& key, const py::handle& v) {
  std::shared_ptr<const toml::node> n = scalar_node(scalar_kind(v), v);
  if (!n && is_sequence(v)) n = array_node(v);
  if (n) return n;
  throw py::type_error("settings['" + key + "']: a " +
                       std::string(py::str(v.get_type().attr("__name__"))) +
                       " is not a setting value (bool, int, float, str or a list of them)");
}

}  // namespace

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& x : j) l.append(to_python(x));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, x] : j.items()) d[py::str(k)] = to_python(x);
      return d;
    }
    default: return py::none();  // binary and discarded values: never in bubbledem's JSON
  }
}

std::string path_of(const py::object& o) {
  if (o.is_none()) return "";
  return py::str(py::module_::import("os").attr("fspath")(o));
}

RunInputs run_inputs(const py::object& experiment, const py::object& shape,
                     std::optional<double> theta_deg, std::optional<double> x0_um,
                     std::optional<std::int64_t> posture, const py::object& settings) {
  RunInputs in;
  in.experiment = path_of(experiment);
  in.shape = path_of(shape);
  in.theta_deg = theta_deg;
  in.x0_um = x0_um;
  in.posture = posture;
  if (settings.is_none()) return in;
  if (!py::hasattr(settings, "items")) throw py::type_error("settings: expected a dict of config keys");
  for (const auto& item : settings.attr("items")()) {
    auto kv = item.cast<py::tuple>();
    const std::string key = py::str(kv[0]);
    in.settings.emplace_back(key, setting_node(key, kv[1]));
  }
  return in;
}

void register_errors(py::module_& m) {
  (void)m;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const SimulationError& e) {
      PyErr_SetString(PyExc_RuntimeError, (std::string("simulation failed: ") + e.what()).c_str());
    }
  });
}

}  // namespace bubbledem::python
