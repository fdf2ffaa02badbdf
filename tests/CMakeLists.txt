include(Catch)

add_library(trajan_test_main OBJECT test_main.cc)
target_link_libraries(trajan_test_main PUBLIC Catch2::Catch2)

# One executable for the whole suite keeps the build short on two cores; CTest sees every test case by name.
add_executable(trajan_tests
  core/polynomial_test.cc
  core/piecewise_polynomial_test.cc
  core/trajectory_summary_test.cc
  profiles/bang_bang_test.cc
  profiles/trapezoid_test.cc
  profiles/lfpb_test.cc
  profiles/lfpb_via_points_test.cc
  profiles/linear_quintic_test.cc
  profiles/linear_circular_test.cc
  profiles/jerk_limited_motion_test.cc
  profiles/double_s_test.cc
  profiles/double_s_via_points_test.cc
  profiles/cubic_test.cc
  profiles/quintic_test.cc
  profiles/cubic_spline_test.cc
  profiles/quintic_spline_test.cc
  profiles/synchronise_test.cc
  profiles/profile_registry_test.cc
  lie/so3_test.cc
  lie/so3_trajectory_test.cc
  lie/se3_trajectory_test.cc
  lie/se3_screw_test.cc
  lie/frenet_frame_test.cc
  lie/tool_axis_test.cc
  io/problem_yaml_test.cc
  io/trajectory_csv_test.cc
  io/robot_file_test.cc
  io/batch_and_report_test.cc
  io/gcode_test.cc
  io/atomic_output_test.cc
  robot/kinematics_test.cc
  robot/inverse_kinematics_test.cc
  robot/motor_rating_test.cc
  dynamics/dynamics_test.cc
  dynamics/inverse_dynamics_derivatives_test.cc
  dynamics/rigid_body_model_test.cc
  simulate/simulator_test.cc
  simulate/stiffness_guarded_runge_kutta_test.cc
  simulate/force_control_test.cc
  path/time_optimal_parameterisation_test.cc
  path/jerk_limited_parameterisation_test.cc
  path/linear_circular_path_test.cc
  identify/identify_test.cc
  optimise/optimiser_test.cc
  optimise/min_time_bound_test.cc
  optimise/transcription_test.cc
  optimise/interior_point_test.cc)
# The real Panda log (Gaz et al. 2019) is GPL-3.0: it is never copied into the project; its test reads it by path
# from ../shared and exists only where that folder does.
set(TRAJAN_PANDA_LOG_DIR "${PROJECT_SOURCE_DIR}/../shared/data/logs/panda_gaz2019")
if(EXISTS "${TRAJAN_PANDA_LOG_DIR}/panda_traj1_1khz.csv")
  target_sources(trajan_tests PRIVATE identify/panda_log_test.cc)
  target_compile_definitions(trajan_tests PRIVATE TRAJAN_PANDA_LOG_DIR="${TRAJAN_PANDA_LOG_DIR}")
endif()
target_include_directories(trajan_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trajan_tests PRIVATE trajan_test_main trajan_io trajan_optimise Catch2::Catch2 NLopt::nlopt)
target_compile_definitions(trajan_tests PRIVATE TRAJAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(trajan_tests)

# The CLI is tested end to end: exit codes, messages and the files it writes (or does not write).
add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:trajan> ${PROJECT_SOURCE_DIR})
# Faults and load (issue 18): full disks, file-size limits, killed workers and batches, concurrent writers, and a
# load test (TRAJAN_LOAD_PROBLEMS, 300 by default here; the README's figures are from 10,000).
add_test(NAME faults COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults/faults_test.sh $<TARGET_FILE:trajan> ${PROJECT_SOURCE_DIR})
# The installed CMake package and CLI, used from an out-of-tree consumer (examples/consumer). Not in the sanitizer
# and fuzzing build (scripts/harden): its libraries need instrumented consumers, and the package is the same.
if(NOT TRAJAN_SANITIZE AND NOT TRAJAN_FUZZ)
  add_test(NAME install_package
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_package -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DPYTHON=$<$<TARGET_EXISTS:trajan_python>:${Python_EXECUTABLE}>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
endif()
# scripts/batch.sbatch on a one-node Slurm started by the test itself (issue 17), where Debian's slurmctld, slurmd
# and munge are installed (scripts/install-deps installs them).
find_program(TRAJAN_SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(TRAJAN_MUNGED munged PATHS /usr/sbin)
if(TRAJAN_SLURMCTLD AND TRAJAN_MUNGED AND NOT TRAJAN_SANITIZE AND NOT TRAJAN_FUZZ)
  add_test(NAME slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:trajan> ${PROJECT_SOURCE_DIR})
endif()
# The compare page rendered by a headless browser (Debian's chromium, installed by scripts/install-deps).
find_program(TRAJAN_CHROMIUM chromium)
if(TRAJAN_CHROMIUM AND NOT TRAJAN_SANITIZE AND NOT TRAJAN_FUZZ)
  add_test(NAME report_page
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/page_test.sh $<TARGET_FILE:trajan> ${PROJECT_SOURCE_DIR}
                   ${TRAJAN_CHROMIUM})
endif()
