#pragma once
// Output columns (trajectory.csv, series.csv) as numpy arrays.
#include <pybind11/pybind11.h>

#include <vector>

#include "bubbledem/io/run_writer.hpp"

namespace bubbledem::python {

// {name: array} in the columns' order: float64 (real), int64 (integer), bool, str (text).
pybind11::dict columns_dict(const std::vector<io::TrajectoryColumn>& columns);

}  // namespace bubbledem::python
