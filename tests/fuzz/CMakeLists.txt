# libFuzzer targets, one per reader (issue 8). Built with clang (TRAJAN_FUZZ=ON, see scripts/harden): the libraries
# get coverage instrumentation from -fsanitize=fuzzer-no-link, each target links libFuzzer's main.
foreach(reader problem_yaml robot_yaml urdf csv gcode manifest)
  add_executable(fuzz_${reader} ${reader}_fuzz.cc)
  target_link_libraries(fuzz_${reader} PRIVATE trajan_io)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
