#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan optimise PROBLEM.yaml [--objective min-time|min-jerk|time-jerk] [--solver ipopt|nlopt[:ALG]]
//  [--output traj.csv] [--summary summary.csv] [--sweep w1,w2,...] [--quiet]` (alias `optimize`).
void add_optimise_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
