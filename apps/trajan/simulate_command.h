#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan simulate PROBLEM.yaml --trajectory traj.csv [--controller NAME] [--robot R] [--log log.csv]
//  [--summary s.csv] [--rate HZ]`
void add_simulate_command(CLI::App& app, int& exit_code);

// `trajan torques traj.csv --robot ROBOT [--output tau.csv]`
void add_torques_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
