add_executable(trajan_bench bench_main.cc)
target_link_libraries(trajan_bench PRIVATE trajan_profiles benchmark::benchmark)
