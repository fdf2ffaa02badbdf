# The Python module `trajan` (pybind11), built into build/python/ (PYTHONPATH=build/python) and installed into the
# prefix's dist-packages; its pytest suite (python/tests) runs under CTest. NO_EXTRAS: no link-time optimisation
# (GCC's LTO linker prints notes on every build) and no stripping.
pybind11_add_module(trajan_python NO_EXTRAS trajan_module/module.cc trajan_module/trajectories.cc trajan_module/robots.cc
                    trajan_module/simulation.cc)
set_target_properties(trajan_python PROPERTIES OUTPUT_NAME trajan LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(trajan_python PRIVATE trajan_io trajan_optimise)

set(TRAJAN_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the Python module, relative to the prefix (Debian's layout)")
install(TARGETS trajan_python LIBRARY DESTINATION ${TRAJAN_PYTHON_INSTALL_DIR})

if(TRAJAN_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # The example script, as a user runs it: every profile on the default problem, plotted with matplotlib.
  add_test(NAME python_example COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/compare_profiles.py
                                       ${PROJECT_SOURCE_DIR}/problems/default.yaml ${CMAKE_CURRENT_BINARY_DIR}/profiles.png)
  set_tests_properties(python python_example PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TRAJAN_CLI=$<TARGET_FILE:trajan>;TRAJAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
