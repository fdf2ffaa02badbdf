# The installed package, used as a user would (issue 17): `cmake --install` into a fresh prefix, the out-of-tree
# consumer of examples/consumer configured with find_package(trajan) against that prefix only, built and run on the
# default problem, and its figures compared with the installed CLI's summary CSVs (same code, so the same digits).
# The Python module, where the build made one, is imported from the prefix alone and must give the same figure.
# Run as: cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCXX_COMPILER=... [-DPYTHON=...] -P consumer_test.cmake

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

# The value in column `column` (0-based) of the CSV row whose first field is `key`.
function(csv_field file key column result)
  file(STRINGS "${file}" rows REGEX "^${key},")
  if(NOT rows)
    message(FATAL_ERROR "${file}: no row ${key}")
  endif()
  list(GET rows 0 row)
  string(REPLACE "," ";" fields "${row}")
  list(GET fields ${column} value)
  set(${result} "${value}" PARENT_SCOPE)
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(installed bin/trajan include/trajan/optimise/optimiser.h lib/cmake/trajan/trajanConfig.cmake)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "cmake --install did not install ${installed}")
  endif()
endforeach()

# Only the prefix: the consumer must not see the source or build tree.
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer" -B "${WORK_DIR}/consumer" -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/consumer")
set(problem "${SOURCE_DIR}/problems/default.yaml")
run("${WORK_DIR}/consumer/trajan_consumer" "${problem}")
set(consumer "${output}")
message(STATUS "consumer:\n${consumer}")

run("${prefix}/bin/trajan" generate "${problem}" --output "${WORK_DIR}/generated.csv"
    --summary "${WORK_DIR}/generated-summary.csv")
run("${prefix}/bin/trajan" optimise "${problem}" --output "${WORK_DIR}/optimised.csv"
    --summary "${WORK_DIR}/optimised-summary.csv" --quiet)
csv_field("${WORK_DIR}/generated-summary.csv" double-s 1 generated)
csv_field("${WORK_DIR}/optimised-summary.csv" min-time 1 optimised)
foreach(expected "double-s ${generated} " "min-time ${optimised} Solve_Succeeded")
  string(FIND "${consumer}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer printed\n${consumer}\nwithout '${expected}' (from the installed CLI)")
  endif()
endforeach()

file(GLOB modules "${prefix}/lib/python*/dist-packages/trajan*.so")
if(PYTHON AND NOT modules)
  message(FATAL_ERROR "the build made a Python module, but cmake --install put none in ${prefix}/lib/python*/dist-packages")
endif()
if(PYTHON)
  list(GET modules 0 module)  # (no ';' in the code below: CMake would split the argument there)
  get_filename_component(site "${module}" DIRECTORY)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
      "import trajan\nprint(repr(trajan.generate(trajan.load_problem('${problem}')).duration), trajan.__file__)")
  if(NOT output MATCHES "^${generated} ${site}/")
    message(FATAL_ERROR "the installed Python module printed '${output}', not ${generated} from ${site}")
  endif()
endif()
