#pragma once
// The parts of the bubbledem module, each adding its functions to it (python/module.cpp).
#include <pybind11/pybind11.h>

namespace bubbledem::python {

void bind_run(pybind11::module_& m);       // simulate() and the Run it returns
void bind_config(pybind11::module_& m);    // config_defaults(), config()
void bind_critical(pybind11::module_& m);  // critical(), shape()
void bind_study(pybind11::module_& m);     // study()

}  // namespace bubbledem::python
