// The Python module `trajan` (pybind11 + numpy): problems, generators, the optimiser, robots and their dynamics,
// simulation and identification, as the CLI runs them (issue 17). Errors are exceptions carrying the library's
// messages: trajan.InvalidInput (a ValueError) for bad input, trajan.OutputError (an OSError); the long calls
// (optimise, simulate, identify) release the GIL.

#include <pybind11/pybind11.h>

#include "bindings.h"
#include "trajan/core/error.h"
#include "trajan/io/atomic_file.h"

PYBIND11_MODULE(trajan, m) {
  m.doc() = "trajan: trajectories for robot manipulators - generate, optimise, simulate, identify";
  pybind11::register_exception<trajan::InvalidInput>(m, "InvalidInput", PyExc_ValueError);
  pybind11::register_exception<trajan::io::OutputError>(m, "OutputError", PyExc_OSError);
  trajan::python::bind_trajectories(m);
  trajan::python::bind_robots(m);
  trajan::python::bind_simulation(m);
}
