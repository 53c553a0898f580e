#include "python/columns.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdint>

namespace bubbledem::python {
namespace {

namespace py = pybind11;
using namespace pybind11::literals;

py::object column_array(const io::TrajectoryColumn& c) {
  using Kind = io::TrajectoryColumn::Kind;
  switch (c.kind) {
    case Kind::real: return py::array_t<double>(c.values.size(), c.values.data());
    case Kind::integer: {
      py::array_t<std::int64_t> a(c.values.size());
      for (size_t i = 0; i < c.values.size(); ++i) a.mutable_at(i) = static_cast<std::int64_t>(c.values[i]);
      return a;
    }
    case Kind::boolean: {
      py::array_t<bool> a(c.values.size());
      for (size_t i = 0; i < c.values.size(); ++i) a.mutable_at(i) = c.values[i] != 0;
      return a;
    }
    case Kind::text: return py::module_::import("numpy").attr("array")(c.labels, "dtype"_a = "str");
  }
  return py::none();
}

}  // namespace

py::dict columns_dict(const std::vector<io::TrajectoryColumn>& columns) {
  py::dict d;
  for (const auto& c : columns) d[py::str(c.name)] = column_array(c);
  return d;
}

}  // namespace bubbledem::python
