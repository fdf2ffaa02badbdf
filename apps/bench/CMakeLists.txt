# Google Benchmark (Debian's libbenchmark-dev): one executable, one file per capability.
add_executable(trajan_bench profiles_bench.cc piecewise_polynomial_bench.cc)
target_link_libraries(trajan_bench PRIVATE trajan_profiles benchmark::benchmark benchmark::benchmark_main)
set_target_properties(trajan_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
