# One library per layer, so that the dependency direction of DESIGN.md is enforced by the linker:
# core <- profiles, lie <- io.
add_library(trajan_core
  core/polynomial.cc
  core/piecewise_polynomial.cc
  core/segment_builder.cc
  core/joint_limits.cc
  core/trajectory_summary.cc
  core/interruption.cc)
target_include_directories(trajan_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(trajan_core PUBLIC Eigen3::Eigen)

add_library(trajan_profiles
  profiles/problem.cc
  profiles/bang_bang.cc
  profiles/trapezoid.cc
  profiles/lfpb.cc
  profiles/lfpb_via_points.cc
  profiles/linear_quintic.cc
  profiles/linear_circular.cc
  profiles/linear_circular_summary.cc
  profiles/joint_motion.cc
  profiles/cruise_motion.cc
  profiles/jerk_limited_motion.cc
  profiles/synchronised_motion.cc
  profiles/double_s.cc
  profiles/double_s_via_points.cc
  profiles/cubic.cc
  profiles/quintic.cc
  profiles/hermite_spline.cc
  profiles/cubic_spline.cc
  profiles/quintic_spline.cc
  profiles/synchronise.cc
  profiles/time_allocation.cc
  profiles/profile_registry.cc)
target_link_libraries(trajan_profiles PUBLIC trajan_core)

add_library(trajan_lie
  lie/so3.cc
  lie/so3_trajectory.cc
  lie/se3_trajectory.cc
  lie/se3_screw.cc
  lie/frenet_frame.cc
  lie/tool_axis.cc)
target_link_libraries(trajan_lie PUBLIC trajan_profiles)

add_library(trajan_robot
  robot/robot_model.cc
  robot/kinematics.cc
  robot/inverse_kinematics.cc
  robot/motor_rating.cc)
target_link_libraries(trajan_robot PUBLIC trajan_core trajan_lie)

add_library(trajan_dynamics
  dynamics/inertial_parameters.cc
  dynamics/rigid_body_model.cc
  dynamics/inverse_dynamics.cc
  dynamics/inverse_dynamics_derivatives.cc
  dynamics/mass_matrix.cc
  dynamics/coriolis_matrix.cc
  dynamics/forward_dynamics.cc
  dynamics/regressor.cc
  dynamics/workspace.cc)
target_link_libraries(trajan_dynamics PUBLIC trajan_robot)

add_library(trajan_path path/joint_path.cc path/cartesian_path.cc path/path_grid.cc
  path/time_optimal_parameterisation.cc path/jerk_limited_transcription.cc path/jerk_limited_parameterisation.cc
  path/linear_circular_path.cc path/timed_path.cc path/uniform_slow_down.cc path/problem_path.cc)
target_link_libraries(trajan_path PUBLIC trajan_dynamics trajan_profiles trajan_optimise)

add_library(trajan_control
  control/controller.cc
  control/pd.cc
  control/computed_torque.cc
  control/augmented_pd.cc
  control/workspace_pd.cc
  control/adaptive_computed_torque.cc
  control/task_space_terms.cc
  control/force_control.cc
  control/impedance.cc
  control/hybrid_constrained.cc
  control/hybrid_selection.cc)
target_link_libraries(trajan_control PUBLIC trajan_dynamics)

add_library(trajan_simulate simulate/simulator.cc simulate/environment.cc simulate/plane_constraint.cc
  simulate/stiffness_guarded_runge_kutta.cc simulate/frozen_friction.cc)
target_link_libraries(trajan_simulate PUBLIC trajan_control
  PRIVATE SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared)

add_library(trajan_identify
  identify/base_parameters.cc
  identify/derivative_estimation.cc
  identify/consistent_parameters.cc
  identify/identifier.cc
  identify/excitation.cc)
target_link_libraries(trajan_identify PUBLIC trajan_dynamics PRIVATE Ceres::ceres NLopt::nlopt)

add_library(trajan_io
  io/atomic_file.cc
  io/text_file.cc
  io/yaml_reader.cc
  io/problem_yaml.cc
  io/trajectory_csv.cc
  io/summary_csv.cc
  io/robot_yaml.cc
  io/robot_urdf.cc
  io/robot_urdf_writer.cc
  io/robot_yaml_writer.cc
  io/simulation_setup.cc
  io/log_csv.cc
  io/comparison_report.cc
  io/comparison_page.cc
  io/plots.cc
  io/child_process.cc
  io/manifest.cc
  io/gcode.cc
  io/task_space.cc
  io/pose_generation.cc
  io/waypoint_csv.cc)
target_link_libraries(trajan_io PUBLIC trajan_profiles trajan_lie trajan_path trajan_simulate trajan_identify
                                PRIVATE yaml-cpp urdfdom::urdfdom_model ${TINYXML_LIBRARY})

# Ipopt has no CMake package on Debian 12: pkg-config (coinor-libipopt-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(trajan_optimise
  optimise/waypoint_states.cc
  optimise/min_time.cc
  optimise/via_state_search.cc
  optimise/via_state_polish.cc
  optimise/grid_bound.cc
  optimise/active_limits.cc
  optimise/nlp.cc
  optimise/ipopt_backend.cc
  optimise/interior_point.cc
  optimise/nlopt_backend.cc
  optimise/smooth_transcription.cc
  optimise/optimiser.cc)
target_link_libraries(trajan_optimise PUBLIC trajan_profiles PRIVATE Ceres::ceres PkgConfig::IPOPT NLopt::nlopt)

# The installed package (cmake/trajanConfig.cmake.in): every library as trajan::<layer>, trajan::trajan for all.
add_library(trajan_package INTERFACE)
target_link_libraries(trajan_package INTERFACE trajan_io trajan_optimise)
set(TRAJAN_LAYERS core profiles lie robot dynamics path control simulate identify io optimise)
foreach(layer ${TRAJAN_LAYERS})
  set_target_properties(trajan_${layer} PROPERTIES EXPORT_NAME ${layer})
  list(APPEND TRAJAN_LIBRARIES trajan_${layer})
endforeach()
set_target_properties(trajan_package PROPERTIES EXPORT_NAME trajan)
install(TARGETS ${TRAJAN_LIBRARIES} trajan_package EXPORT trajanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trajan
        FILES_MATCHING PATTERN "*.h")
install(EXPORT trajanTargets NAMESPACE trajan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajan)
include(CMakePackageConfigHelpers)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/trajanConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/trajanConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajan)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/trajanConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/trajanConfig.cmake ${PROJECT_BINARY_DIR}/trajanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/trajan)
