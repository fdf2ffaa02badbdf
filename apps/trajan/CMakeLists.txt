add_executable(trajan main.cc generate_command.cc optimise_command.cc compare_command.cc batch_command.cc batch_merge.cc progress.cc joint_report.cc task_space_input.cc program_following.cc ik_command.cc simulate_command.cc identify_command.cc exit_codes.cc)
target_link_libraries(trajan PRIVATE trajan_io trajan_optimise CLI11::CLI11)
set_target_properties(trajan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS trajan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
