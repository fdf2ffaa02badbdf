# Google Benchmark (Debian's libbenchmark-dev): one executable, one file per capability.
add_executable(trajan_bench profiles_bench.cc piecewise_polynomial_bench.cc dynamics_bench.cc identify_bench.cc
  optimise_bench.cc ik_bench.cc path_bench.cc)
target_link_libraries(trajan_bench PRIVATE trajan_io trajan_optimise benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(trajan_bench PRIVATE TRAJAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(trajan_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# orocos KDL beside trajan (issue 20), where Debian's liborocos-kdl-dev is installed (scripts/install-deps).
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_sources(trajan_bench PRIVATE kdl_bench.cc)
  target_include_directories(trajan_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(trajan_bench PRIVATE ${orocos_kdl_LIBRARIES})
endif()
