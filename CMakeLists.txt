cmake_minimum_required(VERSION 3.25)
project(trajan VERSION 0.1.0 LANGUAGES CXX)

# Release unless the caller asks otherwise: the benchmarks and the 1,000-case property tests want optimised code.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

option(TRAJAN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(TRAJAN_BUILD_BENCH "Build the Google Benchmark executable" ON)
option(TRAJAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(TRAJAN_BUILD_PYTHON "Build the Python module (pybind11), when pybind11 and Python are found" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# trajan never reads errno after a math function: without that duty GCC inlines std::sqrt as one instruction instead
# of a call behind a NaN test (the jerk-limited solver takes a dozen per solve: 3 % of its time). Results are bitwise
# the same (sqrt is correctly rounded either way); system calls still set errno.
add_compile_options(-fno-math-errno)
# GCC 12 reports -Wrestrict on ordinary std::string concatenation at -O2 (a false positive, GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(TRAJAN_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

# Hardening builds (issue 8, scripts/harden): the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer,
# any report fatal; and libFuzzer targets for every reader (clang only).
option(TRAJAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRAJAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(TRAJAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TRAJAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRAJAN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(urdfdom REQUIRED)
# TinyXML (urdfdom's own XML library, libtinyxml-dev): identified URDF robots are written by editing the user's file
# in place, so that every element urdfdom does not model (transmissions, Gazebo tags, comments) is kept.
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)

if(TRAJAN_BUILD_TESTS)
  enable_testing()  # before every subdirectory that adds tests (tests/, python/)
endif()

# The Python module links the static libraries into a shared object: position-independent code throughout.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

add_subdirectory(lib/trajan)
add_subdirectory(apps/trajan)

# Python (issue 17): Debian's python3-numpy, -pytest and -matplotlib belong to /usr/bin/python3, so it is preferred
# to an interpreter earlier on PATH (pyenv, a venv), which would not have them; -DPython_EXECUTABLE=... overrides.
# Not in the sanitizer and fuzzing builds (an instrumented module needs an instrumented interpreter).
if(TRAJAN_BUILD_PYTHON AND NOT TRAJAN_SANITIZE AND NOT TRAJAN_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "trajan: no Python module (pybind11-dev and python3-dev are needed)")
  endif()
endif()

if(TRAJAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(apps/bench)
endif()

if(TRAJAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(TRAJAN_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  add_subdirectory(tests)
endif()
