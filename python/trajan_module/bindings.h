#pragma once

// The parts of the Python module, one file each: trajectories (problems, generators, the optimiser), robots (files,
// kinematics, dynamics), simulation and identification.

#include <pybind11/pybind11.h>

namespace trajan::python {

void bind_trajectories(pybind11::module_& m);
void bind_robots(pybind11::module_& m);
void bind_simulation(pybind11::module_& m);

}  // namespace trajan::python
