#pragma once
// The parts of the bubbledem module, each adding its functions to it (python/module.cpp).
#include <pybind11/pybind11.h>

#include <memory>

#include "bubbledem/physics/trajectory_result.hpp"

namespace bubbledem::python {

void bind_run(pybind11::module_& m);       // simulate() and the Run it returns
void bind_config(pybind11::module_& m);    // config_defaults(), config()
void bind_critical(pybind11::module_& m);  // critical(), shape()
void bind_study(pybind11::module_& m);     // study()
void bind_swarm(pybind11::module_& m);     // swarm() and the Swarm it returns
void bind_efficiency(pybind11::module_& m);  // efficiency()

// A bubbledem.Run of a result (the swarm's particles share their swarm's result through it).
pybind11::object wrap_run(std::shared_ptr<const TrajectoryResult> result);

}  // namespace bubbledem::python
