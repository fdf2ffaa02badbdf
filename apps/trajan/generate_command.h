#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan generate PROBLEM.yaml [--profile NAME] [--output traj.csv] [--summary summary.csv] [--rate HZ] ...`
void add_generate_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
